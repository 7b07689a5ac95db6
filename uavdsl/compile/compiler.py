"""Checked :class:`~uavdsl.model.Mission` -> ASP program (instance facts + domain modules).

The compiler does in Python what is cheap there and costly in ASP: the static
geometry. It emits, besides the objects and the neighbour graph, the location
pairs within radio range, the connected components of the fixed relay network
and which of them cover each location, identical UAVs (for symmetry
breaking) and a lower bound on the mission length from shortest paths. The
encoding that consumes these facts is explained in ``docs/asp.md``.

    >>> program = compile_mission(mission, "aware")      # doctest: +SKIP
    >>> print(program.facts)                             # doctest: +SKIP
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from uavdsl.compile.bounds import length_lower_bound
from uavdsl.compile.size import check_program_size
from uavdsl.compile.terms import name_term, point_term
from uavdsl.model import Mission, Point, pairs_within, squared_distance

__all__ = [
    "STRATEGIES",
    "Program",
    "compile_mission",
    "module_path",
    "strategy_modules",
    "twins",
    "uav_link_encoding",
    "uav_link_facts",
]

STRATEGIES = ("aware", "optimistic", "unaware")
"""Strategy names (docs/world-model.md), in the order ``--strategy all`` runs them."""

_DOMAIN = {
    "aware": ("motion.lp", "network.lp", "pictures.lp", "aware.lp"),
    "optimistic": ("motion.lp", "pictures.lp", "optimistic.lp"),
    "unaware": ("motion.lp", "pictures.lp", "unaware.lp"),
}


def module_path(name: str) -> Path:
    """The file of a packaged ASP module (``uavdsl/compile/asp/NAME``)."""
    path = Path(str(resources.files("uavdsl.compile") / "asp" / name))
    if not path.is_file():
        raise FileNotFoundError(f"no ASP module {name!r} in {path.parent}")
    return path


def strategy_modules(strategy: str, *, planner: bool = True) -> tuple[Path, ...]:
    """The domain modules of a strategy, plus ``planning.lp`` when ``planner``.

    Agents reusing the domain description for diagnosis pass ``planner=False``.
    """
    if strategy not in _DOMAIN:
        raise ValueError(f"unknown strategy {strategy!r}; expected one of {', '.join(STRATEGIES)}")
    names = _DOMAIN[strategy] + (("planning.lp",) if planner else ())
    return tuple(module_path(n) for n in names)


@dataclass(frozen=True)
class Program:
    """A mission compiled for one strategy: instance facts and the modules to load with them.

    ``length_bound`` is a proven lower bound on the mission length under the
    strategy (``None`` when some target cannot be reached at all).
    """

    mission: str
    strategy: str
    objectives: tuple[str, ...]
    horizon: int
    facts: str
    modules: tuple[Path, ...]
    length_bound: int | None

    @property
    def module_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.modules)

    def clingo_command(self, directory: str = "OUT") -> str:
        """The plain-clingo command that reproduces the optimal plan from written files."""
        files = " ".join(f"{directory}/{n}" for n in ("instance.lp", *self.module_names))
        return f"clingo {files}"


def compile_mission(mission: Mission, strategy: str = "aware", *, starts: bool = True) -> Program:
    """Compile a checked mission for one strategy (``aware``, ``optimistic``, ``unaware``).

    ``starts=False`` leaves out the UAVs' start locations (``start/2``), for programs
    that begin from another state: an agent's replanning starts where it believes
    every UAV is now.

    Raises :class:`~uavdsl.compile.size.ProgramTooLarge` before building
    anything when the program would exceed the limits of :mod:`uavdsl.limits`.
    """
    check_program_size(mission)
    modules = strategy_modules(strategy)
    bound = length_lower_bound(mission, strategy)
    writer = _FactWriter()
    _header(writer, mission, strategy, modules, bound)
    _objects(writer, mission, starts)
    _geometry(writer, mission)
    if strategy == "aware":
        _radio(writer, mission)
    _planning(writer, mission, bound, strategy)
    return Program(
        mission=mission.name,
        strategy=strategy,
        objectives=tuple(mission.objectives),
        horizon=mission.horizon,
        facts=writer.text(),
        modules=modules,
        length_bound=bound,
    )


class _FactWriter:
    """Collects fact lines; terms are built only through :mod:`uavdsl.compile.terms`."""

    def __init__(self) -> None:
        self._lines: list[str] = []

    def comment(self, text: str) -> None:
        self._lines.append(f"% {_printable(text)}")

    def blank(self) -> None:
        self._lines.append("")

    def fact(self, predicate: str, *args: object) -> None:
        self._lines.append(f"{predicate}({','.join(str(a) for a in args)}).")

    def raw(self, line: str) -> None:
        self._lines.append(line)

    def text(self) -> str:
        return "\n".join(self._lines) + "\n"


_UNPRINTABLE = re.compile(r"[^\x20-\x7e]")


def _printable(text: str) -> str:
    """Comment text on one line: a file name cannot end the comment and inject code."""
    return _UNPRINTABLE.sub("?", text)


def _header(
    w: _FactWriter, mission: Mission, strategy: str, modules: Iterable[Path], bound: int | None
) -> None:
    w.comment(f"uavdsl instance: mission {mission.name}, strategy {strategy}")
    w.comment(f"source: {mission.source}")
    w.comment(f"objectives: {', '.join(mission.objectives)}; horizon {mission.horizon}")
    w.comment(f"modules: {' '.join(p.name for p in modules)}")
    w.comment("run: clingo instance.lp " + " ".join(p.name for p in modules))
    w.blank()
    w.comment("clingo's incremental mode: solve horizons 0..horizon, stop at the first plan")
    w.raw(f"#const imax={mission.horizon + 1}.")
    if tuple(mission.objectives)[:1] == ("staleness",):
        w.comment("staleness first: every horizon must be tried (see docs/asp.md)")
        w.raw(f"#const imin={mission.horizon + 1}.")
    w.blank()


def _objects(w: _FactWriter, mission: Mission, starts: bool) -> None:
    w.comment("objects")
    w.fact("base", name_term(mission.base))
    for r in mission.relays:
        w.fact("relay", name_term(r))
    for t in mission.targets:
        w.fact("target", name_term(t))
    for u in mission.uavs:
        w.fact("uav", name_term(u))
    w.blank()
    w.comment("where things are: fixed radio nodes, targets" + (", UAV starts" if starts else ""))
    for n in (mission.base, *mission.relays):
        w.fact("node_at", name_term(n), point_term(mission.position[n]))
    for t in mission.targets:
        w.fact("target_at", name_term(t), point_term(mission.position[t]))
    for u in mission.uavs if starts else ():
        w.fact("start", name_term(u), point_term(mission.position[u]))
    w.blank()


def _geometry(w: _FactWriter, mission: Mission) -> None:
    w.comment("locations, and neighbour pairs (both directions) from move range, link, nofly")
    for p in mission.locations:
        w.fact("location", point_term(p))
    neighbours = mission.neighbours
    for p in mission.locations:
        for q in neighbours.get(p, ()):
            w.fact("neighbour", point_term(p), point_term(q))
    w.blank()


def _components(mission: Mission) -> tuple[dict[str, str], list[tuple[str, str]]]:
    """Components of the fixed network (named by first member) and its links, in order."""
    fixed = (mission.base, *mission.relays)
    points = [mission.position[n] for n in fixed]
    parent = list(range(len(fixed)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    links = sorted(pairs_within(points, mission.radio_range))
    for i, j in links:
        a, b = find(i), find(j)
        if a != b:
            parent[max(a, b)] = min(a, b)
    component = {n: fixed[find(i)] for i, n in enumerate(fixed)}
    return component, [(fixed[i], fixed[j]) for i, j in links]


def _near_count(values: list[int], radius: int) -> int:
    """How many pairs :func:`_near_values` would return for the sorted distinct ``values``,
    counted in one sweep without building them (they can be many more than the
    locations: close x values far apart in y)."""
    count, first = 0, 0
    for i, b in enumerate(values):
        while b - values[first] > radius:
            first += 1
        count += 2 * (i - first) + 1
    return count


def _near_values(values: list[int], radius: int) -> list[tuple[int, int]]:
    """Pairs ``(a, b)`` of the sorted distinct ``values`` with ``|a - b| <= radius``, each
    value with itself and both directions, in order."""
    pairs: list[tuple[int, int]] = []
    first = 0
    for b in values:
        while b - values[first] > radius:
            first += 1
        for a in values[first:]:
            if a > b:
                break
            pairs.append((a, b))
            if a != b:
                pairs.append((b, a))
    return sorted(pairs)


def uav_link_encoding(mission: Mission) -> str:
    """Which encoding of network.lp's links between two UAVs grounds fewer rules: ``pairs``
    or ``offsets`` (:func:`uav_link_facts`); ``none`` for a mission with one UAV."""
    return _choose_uav_links(mission)[0]


def uav_link_facts(mission: Mission, encoding: str | None = None) -> str:
    """The facts of network.lp's links between two UAVs, in ``encoding`` (default: the one
    that grounds fewer rules, which the compiler writes).

    ``pairs``: ``in_range/2``, a rule per pair of locations within radio range, per
    UAV and step. ``offsets``: ``x_near/2``, ``y_near/2`` and ``radio_reach/1``, a rule
    per pair of close x (or y) values and per pair of offsets, per pair of UAVs and
    step. On a lattice the offsets are tens of times fewer (900 locations, radio
    range 7: 325 against 17 600 per UAV and step), but with a long radio range over
    scattered coordinates they can outnumber the pairs. Both give the same links.
    """
    w = _FactWriter()
    _uav_links(w, mission, encoding)
    return w.text()


def _choose_uav_links(
    mission: Mission, encoding: str | None = None
) -> tuple[str, list[int], list[int], dict[int, list[int]]]:
    """The encoding (chosen when ``None``: ``none`` for one UAV), the sorted distinct x and
    y values and the location pairs within radio range (bounded by ``MAX_RADIO_PAIRS``,
    checked first).

    The close x (and y) values are counted before any pair of them is built, and
    built only when they are fewer than the location pairs, so a mission whose
    close x values are many (far apart in y) never builds them."""
    n = len(mission.uavs)
    uav_pairs = n * (n - 1) // 2
    if encoding is None and uav_pairs == 0:
        return "none", [], [], {}  # no links between UAVs at all
    locations = list(mission.locations)
    r = mission.radio_range
    in_range: dict[int, list[int]] = defaultdict(list)
    for i, j in pairs_within(locations, r):
        in_range[i].append(j)
        in_range[j].append(i)
    xs = sorted({p[0] for p in locations})
    ys = sorted({p[1] for p in locations})
    if encoding is None:
        by_pairs = n * (len(locations) + sum(len(js) for js in in_range.values()))
        close = _near_count(xs, r) + _near_count(ys, r)
        if uav_pairs * close > by_pairs:
            encoding = "pairs"
        else:
            dxs = {a - b for a, b in _near_values(xs, r)}
            dys = {a - b for a, b in _near_values(ys, r)}
            by_offsets = uav_pairs * (close + len(dxs) * len(dys))
            encoding = "offsets" if by_offsets <= by_pairs else "pairs"
    elif encoding not in ("pairs", "offsets"):
        raise ValueError(f"unknown encoding {encoding!r}; expected pairs or offsets")
    return encoding, xs, ys, in_range


def _uav_links(w: _FactWriter, mission: Mission, encoding: str | None = None) -> None:
    encoding, xs, ys, in_range = _choose_uav_links(mission, encoding)
    if encoding == "none":
        w.comment("no links between UAVs: the mission has one UAV")
        w.blank()
        return
    if encoding == "offsets":
        r = mission.radio_range
        w.comment("UAV-to-UAV links by offsets: x (and y) values within radio range of each other")
        w.fact("radio_reach", r * r)
        for a, b in _near_values(xs, r):
            w.fact("x_near", a, b)
        for a, b in _near_values(ys, r):
            w.fact("y_near", a, b)
        w.blank()
        return
    w.comment("location pairs within radio range (both directions, each location with itself)")
    locations = list(mission.locations)
    terms = [point_term(p) for p in locations]  # built once: there are many pairs
    for i in range(len(locations)):
        for j in sorted([i, *in_range[i]]):
            w.fact("in_range", terms[i], terms[j])
    w.blank()


def _radio(w: _FactWriter, mission: Mission) -> None:
    locations = list(mission.locations)
    _uav_links(w, mission)

    component, links = _components(mission)
    fixed = (mission.base, *mission.relays)
    w.comment("components of the fixed network (base and relays), named by their first member")
    for n in fixed:
        if component[n] == n:
            w.fact("component", name_term(n))
    for n in fixed:
        w.fact("member", name_term(n), name_term(component[n]))
    for a, b in links:
        w.fact("fixed_link", name_term(a), name_term(b))
    w.blank()

    w.comment("which fixed nodes, and so which components, are within radio range of a location")
    node_points = [mission.position[n] for n in fixed]
    covering: dict[Point, list[str]] = defaultdict(list)
    for p, n in _within_each(locations, node_points, fixed, mission.radio_range):
        covering[p].append(n)
    for p in locations:
        comps = dict.fromkeys(component[n] for n in covering[p])
        for c in comps:
            w.fact("covers", name_term(c), point_term(p))
    for p in locations:
        for n in covering[p]:
            w.fact("node_covers", name_term(n), point_term(p))
    w.blank()


def _within_each(
    locations: Sequence[Point], points: Sequence[Point], names: Sequence[str], radius: int
) -> Iterator[tuple[Point, str]]:
    """``(location, name)`` for every named point within ``radius`` of a location, in order."""
    r2 = radius * radius
    cell = max(radius, 1)
    grid: dict[Point, list[int]] = defaultdict(list)
    for i, p in enumerate(points):
        grid[(p[0] // cell, p[1] // cell)].append(i)
    for loc in locations:
        cx, cy = loc[0] // cell, loc[1] // cell
        hits = [
            i
            for gx in (cx - 1, cx, cx + 1)
            for gy in (cy - 1, cy, cy + 1)
            for i in grid.get((gx, gy), ())
            if squared_distance(loc, points[i]) <= r2
        ]
        for i in sorted(hits):
            yield (loc, names[i])


def twins(mission: Mission) -> list[tuple[str, str]]:
    """Consecutive UAVs (declaration order) with the same start: interchangeable in any plan."""
    by_start: dict[Point, list[str]] = defaultdict(list)
    for u in mission.uavs:
        by_start[mission.position[u]].append(u)
    pairs = []
    for u in mission.uavs:
        group = by_start[mission.position[u]]
        i = group.index(u)
        if i + 1 < len(group):
            pairs.append((u, group[i + 1]))
    return pairs


def _planning(w: _FactWriter, mission: Mission, bound: int | None, strategy: str) -> None:
    w.comment("planning: objective priorities (higher first), length bound, twins")
    n = len(mission.objectives)
    for i, objective in enumerate(mission.objectives):
        w.fact("objective", objective, n - i)
    w.fact("first_objective", tuple(mission.objectives)[0])
    if strategy == "aware":
        w.comment("tie-break between equally good plans: fewest UAV steps out of contact")
        w.fact("tie_break", "contact")
    if bound is None:
        w.comment("a target cannot be reached by any UAV: no horizon can succeed")
    w.fact("length_bound", mission.horizon + 1 if bound is None else bound)
    pairs = twins(mission)
    for a, b in pairs:
        w.fact("twin", name_term(a), name_term(b))
    if pairs:
        w.comment("rank of each location in coordinate order, to order the paths of twins")
        for i, p in enumerate(mission.locations):
            w.fact("rank", point_term(p), i)
