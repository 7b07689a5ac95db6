"""Stage 3: checked Mission -> ASP instance facts and domain modules.

:func:`compile_mission` returns a :class:`Program`: the instance facts as text
and the packaged domain modules (``uavdsl/compile/asp/*.lp``) to load with
them. :mod:`uavdsl.compile.terms` maps names and locations to ASP terms and
back. The encoding is explained in ``docs/asp.md``.
"""

from uavdsl.compile.compiler import (
    STRATEGIES,
    Program,
    compile_mission,
    module_path,
    strategy_modules,
)
from uavdsl.compile.size import ProgramTooLarge

__all__ = [
    "STRATEGIES",
    "Program",
    "ProgramTooLarge",
    "compile_mission",
    "module_path",
    "strategy_modules",
]
