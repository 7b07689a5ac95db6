"""Test-suite root: makes ``tests.support`` importable however pytest is started.

``python -m pytest`` puts the working directory on ``sys.path``, plain ``pytest``
does not; shared helpers live in ``tests/support`` and are imported as
``tests.support.missions`` from every test directory.
"""

from __future__ import annotations

import sys
from pathlib import Path

_ROOT = str(Path(__file__).resolve().parent.parent)
if _ROOT not in sys.path:
    sys.path.insert(0, _ROOT)
