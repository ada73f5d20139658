"""``python -m core`` is the ``treadex`` command."""

import sys

from .cli import main

sys.exit(main())
