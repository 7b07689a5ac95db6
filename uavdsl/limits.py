"""Documented limits on what a mission file may ask for.

Every limit is checked before memory is spent on it (a lattice of 10^16
waypoints is rejected from its bounds, not by building it). The values are
listed in ``docs/language.md``; raising one is a deliberate product decision.
"""

from __future__ import annotations

__all__ = [
    "MAX_FILE_BYTES",
    "MAX_INCLUDE_DEPTH",
    "MAX_INCLUDED_FILES",
    "MAX_NAME_LENGTH",
    "MAX_ABS_COORDINATE",
    "MAX_RANGE",
    "MAX_HORIZON",
    "MAX_LOCATIONS",
    "MAX_UAVS",
    "MAX_STATEMENTS",
    "MAX_INT_DIGITS",
    "MAX_RADIO_PAIRS",
    "MAX_POSITION_CELLS",
    "MAX_AGENT_CELLS",
    "MAX_REASONING_WORK",
    "MAX_PLAN_BYTES",
    "MAX_YAML_BYTES",
    "MAX_TRACE_BYTES",
    "MAX_DOCUMENT_DEPTH",
    "MAX_SEED",
    "MAX_TIME_LIMIT",
    "MAX_BUDGET",
    "MAX_TOTAL_BYTES",
    "MAX_LATTICE_POINTS",
    "MAX_DIAGNOSTICS_PER_FILE",
]

MAX_FILE_BYTES = 8 * 1024 * 1024
"""Largest mission file read; bigger files are refused unread."""

MAX_INCLUDE_DEPTH = 16
MAX_INCLUDED_FILES = 256

MAX_NAME_LENGTH = 64
MAX_ABS_COORDINATE = 1_000_000
MAX_RANGE = 1_000_000
MAX_HORIZON = 1_000
MAX_LOCATIONS = 200_000
MAX_UAVS = 64
MAX_STATEMENTS = 500_000

MAX_INT_DIGITS = 12
"""Integer literals longer than this are refused by the parser before conversion."""

MAX_RADIO_PAIRS = 300_000
"""Pairs of locations within radio range that a compiled program may hold (``in_range/2``,
or the links between UAVs by offsets, which the compiler writes only when they are fewer).

Checked by :func:`uavdsl.compile.size.check_program_size` before any fact is
written: beyond it, compiling and grounding alone take minutes and gigabytes.
"""

MAX_POSITION_CELLS = 3_000_000
"""(UAV, location, step) triples a program may have to ground up to the horizon.

Only locations a UAV can have reached by that step count (breadth-first
distance from its start), so large maps with short horizons stay plannable.
"""

# -- the unreliable network (docs/network.md) -------------------------------------------

MAX_BANDWIDTH = 1_000_000
"""Largest ``network bandwidth`` (messages per link, per direction, per step)."""
MAX_PICTURE_SIZE = 10_000
"""Largest ``picture size`` (messages per picture)."""
MAX_TRAFFIC_RATE = 10_000
"""Largest ``rate`` of one background flow (messages per step)."""
MAX_FLOWS = 1_000
"""Most ``traffic`` statements in one mission."""

__all__ += ["MAX_BANDWIDTH", "MAX_PICTURE_SIZE", "MAX_TRAFFIC_RATE", "MAX_FLOWS"]

# -- simulation (uavdsl simulate; docs/agents.md, "Bounded cost") ---------------------

MAX_AGENT_CELLS = 1_000_000
"""(agent, UAV, location, step) cells the agents of one simulation may have to ground.

Every agent grounds every UAV of the mission (the others as the mission plan or an
explanation has them) up to the horizon, and each UAV's radio is related to every
other's, so the count is ``agents x UAVs x position cells`` (see
``MAX_POSITION_CELLS``). Checked by :func:`uavdsl.runtime.simulation.simulate`
before any agent is built; beyond it the simulation is refused (E601)."""

MAX_REASONING_WORK = 10_000_000
"""Work all agents of one simulation may spend reasoning, counted deterministically.

Each reasoning call counts the size of the program it solves (steps ground x UAVs x
locations). Once the agents together have spent this much, they stop reasoning and
follow the mission's lost-link behaviour, and the report says so: the cost of a
simulation is bounded whatever its events (each call is bounded by its conflict
budget, ``uavdsl.runtime.reasoning.CONFLICT_BUDGET``)."""

# -- plan and trace documents (uavdsl.documents) -------------------------------------

MAX_PLAN_BYTES = MAX_FILE_BYTES
"""Largest plan document read (``--plan``, ``check FILE PLAN``); bigger files are refused."""

MAX_YAML_BYTES = 1024 * 1024
"""Largest YAML plan document: reading YAML costs seconds per MiB, JSON far less."""

MAX_TRACE_BYTES = 64 * 1024 * 1024
"""Largest simulation trace read (``render --trace``); the whole trace is embedded in a replay."""

MAX_DOCUMENT_DEPTH = 32
"""Deepest nesting of lists and mappings in a plan or trace document (a plan needs 5)."""

# -- command-line options (uavdsl.cli.options) ---------------------------------------

MAX_SEED = 2**32 - 1
"""Largest ``--seed``: clingo's seeds are unsigned 32-bit integers."""

MAX_TIME_LIMIT = 24 * 60 * 60.0
"""Largest ``--time-limit`` in seconds (a day); a limit is also finite and positive."""

MAX_BUDGET = 10**9
"""Largest agents' ``--budget`` in solver conflicts: clingo counts a solve limit in 32 bits,
and a billion conflicts is days of search; the wall-clock safety net still stops a call."""

# -- the front end, across files and lattices -----------------------------------------

MAX_TOTAL_BYTES = 16 * 1024 * 1024
"""Largest total size of a mission's files (the root and every include), checked while loading."""

MAX_LATTICE_POINTS = 2_000_000
"""Points that a mission's ``waypoints`` lattices may generate in total, overlaps counted:
building the locations costs this much even when the lattices overlap into few."""

MAX_DIAGNOSTICS_PER_FILE = 200
"""Diagnostics shown per file by every output format; the rest are counted in one closing line."""
