"""The project file's identity: its format tag, its version and the limits of what is read."""

#: ``format`` tag of project files.
FORMAT = "treadex-project"
#: Version of the project format this treadex writes (it reads 1 and 2).
VERSION = 2
#: Largest project file read [bytes] (embedded files included).
MAX_PROJECT_BYTES = 64 * 1024 * 1024
#: Deepest nesting of JSON objects and lists a project file may have.
MAX_NESTING = 12
