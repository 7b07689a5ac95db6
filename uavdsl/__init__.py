"""uavdsl: plan and simulate network-aware missions of UAV teams with ASP.

The pipeline is visible in the sub-packages, each consuming the previous
stage's plain data::

    grammar  (text -> AST)          uavdsl.grammar
    checks   (AST -> Mission)       uavdsl.checks
    compile  (Mission -> ASP)       uavdsl.compile
    solve    (ASP -> Plan)          uavdsl.solve
    world    (plain-Python model)   uavdsl.world
    runtime  (agents, simulator)    uavdsl.runtime
    render   (maps, replays)        uavdsl.render
    api      (Python facade)        uavdsl.api     (docs/api.md)
    cli      (Typer front end)      uavdsl.cli

The core never imports :mod:`uavdsl.cli`.
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
