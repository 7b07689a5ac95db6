"""Test-suite root: makes ``tests.support`` importable however pytest is started.

``python -m pytest`` puts the working directory on ``sys.path``, plain ``pytest``
does not; shared helpers live in ``tests/support`` and are imported as
``tests.support.missions`` from every test directory.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from hypothesis import settings

_ROOT = str(Path(__file__).resolve().parent.parent)
if _ROOT not in sys.path:
    sys.path.insert(0, _ROOT)

# Property tests explore new examples locally, but CI must be reproducible: the
# same commit gives the same examples, so a red CI is never a roll of the dice.
settings.register_profile("ci", derandomize=True, database=None)
if os.environ.get("CI"):
    settings.load_profile("ci")
