"""Between the app state and :mod:`core.project` files."""

from core.errors import TreadexError
from core.project import Project, ProjectFile


def project_of_state(state):
    """The :class:`core.project.Project` of a state's current design."""
    snap = state.snapshot()
    files = {key: ProjectFile(filename, data) for key, (filename, data) in snap["files"].items() if data}
    return Project(settings=snap["settings"], units=snap["units"], annotations=tuple(snap["annotations"]), files=files)


def apply_project(state, project):
    """Restore a design from a project; on bad content the previous design stays. Returns True on success."""
    previous = state.snapshot()
    snap = {
        "settings": project.settings,
        "units": project.units,
        "annotations": list(project.annotations),
        "files": {key: (f.filename, f.data) for key, f in project.files.items()},
    }
    for key in ("tread_image", "footprint_map", "road_file"):
        snap["files"].setdefault(key, ("", b""))
    if not snap["files"]["tread_image"][1]:
        return state._reject("project: no tread image embedded")
    try:
        ok = state.restore(snap)
    except (TreadexError, ValueError) as exc:  # unknown setting names, out-of-bounds values
        state.restore(previous)
        return state._reject(f"project: {str(exc).splitlines()[0]}")
    if not ok:
        message = state.last_error
        state.restore(previous)
        return state._reject(message)
    return True
