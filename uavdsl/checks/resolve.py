"""Stage 2: the statements of a loaded mission -> a checked :class:`~uavdsl.model.Mission`.

:func:`check` resolves names and places, applies the language's defaults
(sensing range = move range, horizon 50, objectives ``length, staleness``),
builds the location set (named objects and lattice points merged by
coordinates, lattices inclusive) and reports every semantic error with a
stable code from :mod:`uavdsl.checks.codes`. A ``Mission`` is built only when
no error was found, so later stages may trust it.

Limits are checked before memory is spent: a lattice's size comes from the
arithmetic of its bounds, and a lattice too large is refused unbuilt.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from itertools import product
from typing import TYPE_CHECKING, Protocol

from uavdsl import limits
from uavdsl.checks.events import event_issues
from uavdsl.checks.geo import geo_reference
from uavdsl.checks.network import check_network
from uavdsl.checks.once import first_of_each
from uavdsl.diagnostics import Diagnostic, Span
from uavdsl.grammar.ast import (
    LOST_LINK_BEHAVIOURS,
    OBJECTIVES,
    Coord,
    EventDecl,
    HorizonDecl,
    IncludeDecl,
    LatticeDecl,
    LinkDecl,
    LostLinkDecl,
    MissionDecl,
    Name,
    NoflyDecl,
    Number,
    ObjectDecl,
    OptimizeDecl,
    Place,
    RangeDecl,
    SharePlansDecl,
    Statement,
    UavDecl,
)
from uavdsl.model import Event, Mission, Point

if TYPE_CHECKING:
    from collections.abc import Mapping

__all__ = [
    "CheckResult",
    "LoadedLike",
    "check",
    "check_statements",
    "sort_diagnostics",
    "suggest",
    "DEFAULT_HORIZON",
    "DEFAULT_OBJECTIVES",
]

DEFAULT_HORIZON = 50
DEFAULT_OBJECTIVES = ("length", "staleness")


class LoadedLike(Protocol):
    """What :func:`check` needs from :class:`uavdsl.grammar.loader.LoadedMission`."""

    @property
    def root(self) -> str: ...

    @property
    def statements(self) -> tuple[Statement, ...]: ...

    @property
    def diagnostics(self) -> tuple[Diagnostic, ...]: ...


@dataclass(frozen=True)
class CheckResult:
    """The outcome of :func:`check`: a mission only when there is no error."""

    mission: Mission | None
    diagnostics: tuple[Diagnostic, ...]

    @property
    def errors(self) -> tuple[Diagnostic, ...]:
        return tuple(d for d in self.diagnostics if d.is_error)


def sort_diagnostics(diags: Iterable[Diagnostic]) -> tuple[Diagnostic, ...]:
    """Deterministic order (file, line, column, code, message); exact repeats dropped."""
    seen: set[Diagnostic] = set()
    unique = []
    for d in diags:
        if d not in seen:
            seen.add(d)
            unique.append(d)
    return tuple(sorted(unique, key=Diagnostic.sort_key))


_SUGGEST_EXHAUSTIVE = 2_000
"""Up to this many candidates, every one is compared by edit distance."""


def _edit_distance(a: str, b: str, limit: int) -> int:
    """Levenshtein distance with adjacent transpositions (``bh`` -> ``hb`` costs 1).

    Gives up with ``limit + 1`` as soon as the distance must exceed ``limit``.
    """
    prev2: list[int] = []
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            cost = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb))
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                cost = min(cost, prev2[j - 2] + 1)
            cur.append(cost)
        if min(cur) > limit:
            return limit + 1
        prev2, prev = prev, cur
    return prev[-1]


def suggest(word: str, candidates: Iterable[str]) -> str | None:
    """The closest candidate to ``word``, as a help line, or None if nothing is close.

    Close means at most one edit per three characters (at least one edit), or
    what :func:`difflib.get_close_matches` finds; ties go to the first in sorted order.
    """
    pool = sorted(set(candidates))
    best: tuple[int, str] | None = None
    if len(pool) <= _SUGGEST_EXHAUSTIVE:
        allowed = max(1, len(word) // 3)
        for c in pool:
            if abs(len(c) - len(word)) <= allowed:
                d = _edit_distance(word, c, allowed)
                if d <= allowed and (best is None or d < best[0]):
                    best = (d, c)
    if best is None:
        close = difflib.get_close_matches(word, pool, n=1, cutoff=0.6)
        best = (0, close[0]) if close else None
    return f"did you mean `{best[1]}`?" if best else None


def _label(p: Point) -> str:
    return f"({p[0]}, {p[1]})"


@dataclass
class _Decl:
    """A named object as declared: its kind, its name node and where it stands."""

    kind: str
    name: Name
    at: Place
    point: Point | None = None


def _once_only_kind(s: Statement) -> tuple[str, str] | None:
    """The kind of a once-only statement of the core language, and how messages quote it."""
    if isinstance(s, MissionDecl):
        return "mission", "`mission`"
    if isinstance(s, RangeDecl):
        return s.kind, f"`{s.kind} range`"
    if isinstance(s, HorizonDecl):
        return "horizon", "`horizon`"
    if isinstance(s, OptimizeDecl):
        return "optimize", "`optimize`"
    if isinstance(s, LostLinkDecl):
        return "lost link", "`lost link`"
    if isinstance(s, SharePlansDecl):
        return "share plans", "`share plans`"
    return None


@dataclass
class _Checker:
    """One run of the checks over one mission; accumulates diagnostics."""

    root: str
    statements: Sequence[Statement]
    diags: list[Diagnostic] = field(default_factory=list)
    decls: dict[str, _Decl] = field(default_factory=dict)
    locations: set[Point] = field(default_factory=set)
    locations_known: bool = True
    """False when a lattice could not be built: coordinate places are then not checked."""
    suggestions_left: int = 20

    # -- reporting -----------------------------------------------------------------

    def error(
        self,
        code: str,
        message: str,
        span: Span,
        help: str | None = None,
        notes: tuple[tuple[str, Span], ...] = (),
    ) -> None:
        self.diags.append(Diagnostic(code, message, span, help=help, notes=notes))

    # -- the whole run -------------------------------------------------------------

    def run(self) -> Mission | None:
        stmts = [s for s in self.statements if not isinstance(s, IncludeDecl)]
        if len(stmts) > limits.MAX_STATEMENTS:
            extra = stmts[limits.MAX_STATEMENTS]
            self.error(
                "E601",
                f"more than {limits.MAX_STATEMENTS} statements",
                extra.span,
                help="split the mission or raise uavdsl.limits.MAX_STATEMENTS",
            )
            return None
        mission_decl = self._structure()
        anchor = mission_decl.name.span if mission_decl else Span.point(self.root)
        singles = self._singletons(stmts)
        radio = self._range(singles.get("radio"), "radio", anchor)
        move = self._range(singles.get("move"), "move", anchor)
        sensing = self._range(singles.get("sensing"), "sensing", None)
        horizon = self._horizon(singles.get("horizon"))
        objectives = self._objectives(singles.get("optimize"))
        self._declare(stmts)
        self._counts(anchor)
        self._resolve_objects()
        self._build_locations(stmts)
        self._resolve_uavs()
        links = self._pairs([s for s in stmts if isinstance(s, LinkDecl)])
        nofly = self._pairs([s for s in stmts if isinstance(s, NoflyDecl)])
        events = self._events([s for s in stmts if isinstance(s, EventDecl)], horizon)
        geo, geo_diags = geo_reference(stmts)
        self.diags += geo_diags
        network = check_network(self, stmts, horizon)
        if any(d.is_error for d in self.diags):
            return None
        assert mission_decl and radio and move and horizon
        by_kind = self._names_by_kind()
        return Mission(
            name=mission_decl.name.value,
            source=self.root,
            radio_range=radio,
            move_range=move,
            sensing_range=sensing if sensing is not None else move,
            horizon=horizon,
            base=by_kind["base"][0],
            relays=by_kind["relay"],
            targets=by_kind["target"],
            uavs=by_kind["uav"],
            waypoints=by_kind["waypoint"],
            position={n: d.point for n, d in self.decls.items() if d.point is not None},
            locations=tuple(sorted(self.locations)),
            links=frozenset(links),
            nofly=frozenset(nofly),
            events=events,
            objectives=objectives,
            description=mission_decl.description,
            spans={n: d.name.span for n, d in self.decls.items()},
            geo=geo,
            network=network,
            lost_link=_lost_link(singles.get("lost link")),
            share_plans="share plans" in singles,
        )

    # -- structure: E201, E206 -----------------------------------------------------

    def _structure(self) -> MissionDecl | None:
        missions = [s for s in self.statements if isinstance(s, MissionDecl)]
        root_stmts = [s for s in self.statements if s.span.file == self.root]
        first = root_stmts[0] if root_stmts else None
        if isinstance(first, MissionDecl):
            return first
        in_root = [m for m in missions if m.span.file == self.root]
        if in_root and first is not None:
            self.error(
                "E201",
                "`mission` must be the first statement of the file",
                in_root[0].span,
                help="move this line to the top of the file",
                notes=(("the file starts here", first.span),),
            )
            return in_root[0]
        self.error(
            "E201",
            "the file does not start with a `mission NAME` statement",
            Span.point(self.root),
            help="add `mission NAME` as the first line",
        )
        return None

    def _singletons(self, stmts: Sequence[Statement]) -> dict[str, Statement]:
        """First occurrence of each once-only statement; repetitions are E206."""
        return first_of_each(self, stmts, _once_only_kind)

    # -- numbers: E205, E301, E601 ---------------------------------------------------

    def _positive(self, num: Number, what: str, maximum: int | None, limit_name: str) -> bool:
        if num.value <= 0:
            self.error("E301", f"{what} must be greater than 0, not {num.value}", num.span)
            return False
        if maximum is not None and num.value > maximum:
            self.error(
                "E601",
                f"{what} {num.value} is beyond the limit of {maximum} ({limit_name})",
                num.span,
            )
            return False
        return True

    def _range(self, decl: Statement | None, kind: str, anchor: Span | None) -> int | None:
        if decl is None:
            if anchor is not None:
                self.error(
                    "E205",
                    f"the mission has no `{kind} range`",
                    anchor,
                    help=f"add a line such as `{kind} range 3`",
                )
            return None
        assert isinstance(decl, RangeDecl)
        ok = self._positive(decl.value, f"the {kind} range", limits.MAX_RANGE, "MAX_RANGE")
        return decl.value.value if ok else None

    def _horizon(self, decl: Statement | None) -> int | None:
        if decl is None:
            return DEFAULT_HORIZON
        assert isinstance(decl, HorizonDecl)
        ok = self._positive(decl.value, "the horizon", limits.MAX_HORIZON, "MAX_HORIZON")
        return decl.value.value if ok else None

    def _objectives(self, decl: Statement | None) -> tuple[str, ...]:
        if decl is None:
            return DEFAULT_OBJECTIVES
        assert isinstance(decl, OptimizeDecl)
        chosen: list[str] = []
        for obj in decl.objectives:
            if obj.value not in OBJECTIVES:
                self.error(
                    "E303",
                    f"unknown objective `{obj.value}`",
                    obj.span,
                    help=suggest(obj.value, OBJECTIVES)
                    or f"the objectives are {', '.join(OBJECTIVES)}",
                )
            elif obj.value in chosen:
                self.error("E303", f"objective `{obj.value}` is listed twice", obj.span)
            else:
                chosen.append(obj.value)
        return (*chosen, *(o for o in DEFAULT_OBJECTIVES if o not in chosen))

    def _coordinate_ok(self, coord: Coord) -> bool:
        ok = True
        for num in (coord.x, coord.y):
            if abs(num.value) > limits.MAX_ABS_COORDINATE:
                self.error(
                    "E601",
                    f"coordinate {num.value} is beyond the limit of "
                    f"±{limits.MAX_ABS_COORDINATE} (MAX_ABS_COORDINATE)",
                    num.span,
                )
                ok = False
        return ok

    # -- names: E101, E202-E204, E601 (UAV count) -----------------------------------

    def _declare(self, stmts: Sequence[Statement]) -> None:
        for s in stmts:
            if isinstance(s, ObjectDecl):
                kind, name, at = s.kind, s.name, s.at
            elif isinstance(s, UavDecl):
                kind, name, at = "uav", s.name, s.at
            else:
                continue
            prev = self.decls.get(name.value)
            if prev is not None:
                self.error(
                    "E101",
                    f"`{name.value}` is already declared (as a {prev.kind})",
                    name.span,
                    help="names are unique across all kinds of object; rename one of them",
                    notes=((f"`{name.value}` first declared here", prev.name.span),),
                )
                continue
            self.decls[name.value] = _Decl(kind, name, at)

    def _names_by_kind(self) -> dict[str, tuple[str, ...]]:
        by_kind: dict[str, list[str]] = {k: [] for k in ("base", "relay", "target", "waypoint")}
        by_kind["uav"] = []
        for n, d in self.decls.items():
            by_kind[d.kind].append(n)
        return {k: tuple(v) for k, v in by_kind.items()}

    def _counts(self, anchor: Span) -> None:
        by_kind = {k: [d for d in self.decls.values() if d.kind == k] for k in ("base", "target")}
        uavs = [d for d in self.decls.values() if d.kind == "uav"]
        bases = by_kind["base"]
        if not bases:
            self.error("E202", "the mission has no base", anchor, help="add `base NAME at (X, Y)`")
        for extra in bases[1:]:
            self.error(
                "E202",
                f"a mission has exactly one base; `{extra.name.value}` is a second one",
                extra.name.span,
                notes=((f"the base `{bases[0].name.value}` is declared here", bases[0].name.span),),
            )
        if not by_kind["target"]:
            self.error(
                "E203", "the mission has no target", anchor, help="add `target NAME at (X, Y)`"
            )
        if not uavs:
            self.error("E204", "the mission has no UAV", anchor, help="add `uav NAME at BASE`")
        if len(uavs) > limits.MAX_UAVS:
            self.error(
                "E601",
                f"more than {limits.MAX_UAVS} UAVs (MAX_UAVS)",
                uavs[limits.MAX_UAVS].name.span,
            )

    # -- places: E102, E401, E402 ----------------------------------------------------

    def _unknown(self, name: Name) -> None:
        # Suggestions cost a scan of the declared names; a file with thousands of
        # unknown names gets them for the first few only.
        self.suggestions_left -= 1
        self.error(
            "E102",
            f"unknown name `{name.value}`",
            name.span,
            help=suggest(name.value, self.decls) if self.suggestions_left >= 0 else None,
        )

    def _resolve_objects(self) -> None:
        """Give every fixed object its point, following ``at NAME`` chains (E402 on cycles)."""
        state: dict[str, int] = {}  # 1: on the current chain, 2: settled
        for start, decl in self.decls.items():
            if decl.kind == "uav" or state.get(start) == 2:
                continue
            chain: list[str] = []
            current = start
            point: Point | None = None
            while True:
                d = self.decls[current]
                chain.append(current)
                state[current] = 1
                at = d.at
                if isinstance(at, Coord):
                    point = at.point if self._coordinate_ok(at) else None
                    break
                target = self.decls.get(at.value)
                if target is None:
                    self._unknown(at)
                    break
                if target.kind == "uav":
                    self._uav_as_place(at)
                    break
                if state.get(at.value) == 2:
                    point = target.point
                    break
                if state.get(at.value) == 1:
                    self._cycle(chain[chain.index(at.value) :])
                    break
                current = at.value
            for n in chain:
                self.decls[n].point = point
                state[n] = 2

    def _resolve_uavs(self) -> None:
        for d in self.decls.values():
            if d.kind == "uav":
                d.point = self._place(d.at)

    def _cycle(self, members: list[str]) -> None:
        decls = sorted((self.decls[m] for m in members), key=lambda d: d.name.span)
        first = decls[0]
        path = " -> ".join(f"`{m}`" for m in (*members, members[0]))
        self.error(
            "E402",
            f"placement cycle: {path}; none of them has a position",
            first.name.span,
            help="place one of them at a coordinate (X, Y)",
            notes=tuple((f"`{d.name.value}` is part of the cycle", d.name.span) for d in decls[1:]),
        )

    def _uav_as_place(self, name: Name) -> None:
        self.error(
            "E401",
            f"`{name.value}` is a UAV, not a location",
            name.span,
            help="use the name of a base, relay, target or waypoint, or a coordinate",
        )

    def _place(self, place: Place) -> Point | None:
        """The location a place denotes, or None (after reporting why) if it is none."""
        if isinstance(place, Name):
            d = self.decls.get(place.value)
            if d is None:
                self._unknown(place)
                return None
            if d.kind == "uav":
                self._uav_as_place(place)
                return None
            return d.point
        if not self._coordinate_ok(place):
            return None
        if self.locations_known and place.point not in self.locations:
            self.error(
                "E401",
                f"no location at {_label(place.point)}",
                place.span,
                help="declare a waypoint there, or use the coordinates of a location",
            )
            return None
        return place.point if self.locations_known else None

    # -- lattices: E302, E601 ---------------------------------------------------------

    def _lattice_size(self, lat: LatticeDecl) -> int | None:
        """The number of points of a valid lattice, from its bounds alone; None if invalid."""
        ok = self._coordinate_ok(lat.start) & self._coordinate_ok(lat.end)
        if not self._positive(lat.step, "the lattice step", None, ""):
            return None
        if not ok:
            return None
        (x0, y0), (x1, y1), s = lat.start.point, lat.end.point, lat.step.value
        if x1 < x0 or y1 < y0:
            self.error(
                "E302",
                f"the lattice ends at {_label((x1, y1))}, before its start {_label((x0, y0))}",
                lat.end.span,
                help="`to` takes the upper-right corner: both coordinates at least the start's",
            )
            return None
        if (x1 - x0) % s or (y1 - y0) % s:
            below = (x0 + (x1 - x0) // s * s, y0 + (y1 - y0) // s * s)
            above = (x0 + -(-(x1 - x0) // s) * s, y0 + -(-(y1 - y0) // s) * s)
            self.error(
                "E302",
                f"step {s} from {_label((x0, y0))} does not reach the end {_label((x1, y1))}",
                lat.end.span,
                help=f"end the lattice at {_label(below)} or {_label(above)}",
            )
            return None
        return ((x1 - x0) // s + 1) * ((y1 - y0) // s + 1)

    def _build_locations(self, stmts: Sequence[Statement]) -> None:
        self.locations = {
            d.point for d in self.decls.values() if d.kind != "uav" and d.point is not None
        }
        lattices: list[tuple[LatticeDecl, int]] = []
        seen: set[tuple[Point, Point, int]] = set()
        for s in stmts:
            if not isinstance(s, LatticeDecl):
                continue
            size = self._lattice_size(s)
            if size is None:
                self.locations_known = False
                continue
            if size > limits.MAX_LOCATIONS:
                self._too_many_locations(s, size)
                continue
            key = (s.start.point, s.end.point, s.step.value)
            if key not in seen:  # an identical lattice adds nothing; do not build it twice
                seen.add(key)
                lattices.append((s, size))
        bound = len(self.locations) + sum(size for _, size in lattices)
        generated = 0
        for lat, size in lattices:  # overlapping lattices cost their full size to build
            generated += size
            if generated > limits.MAX_LATTICE_POINTS:
                self.locations_known = False
                self.error(
                    "E601",
                    f"the waypoints lattices generate {generated} points in total (overlaps "
                    f"counted), beyond the limit of {limits.MAX_LATTICE_POINTS} "
                    "(MAX_LATTICE_POINTS)",
                    lat.span,
                    help="merge overlapping lattices, or use larger steps",
                )
                return
        for lat, _ in lattices:
            if not self.locations_known:
                return
            (x0, y0), (x1, y1), st = lat.start.point, lat.end.point, lat.step.value
            self.locations.update(product(range(x0, x1 + 1, st), range(y0, y1 + 1, st)))
            if bound > limits.MAX_LOCATIONS and len(self.locations) > limits.MAX_LOCATIONS:
                self._too_many_locations(lat, len(self.locations))
                return

    def _too_many_locations(self, lat: LatticeDecl, count: int) -> None:
        self.locations_known = False
        self.error(
            "E601",
            f"the mission would have {count} locations, beyond the limit of "
            f"{limits.MAX_LOCATIONS} (MAX_LOCATIONS)",
            lat.span,
            help="use a larger step or smaller bounds",
        )

    # -- pairs and events: E401, E403, E501, E103, E502 -----------------------------------

    def _pair(self, a: Place, b: Place) -> tuple[Point, Point] | None:
        pa, pb = self._place(a), self._place(b)
        if pa is None or pb is None:
            return None
        if pa == pb:
            self.error(
                "E403",
                f"both ends of the pair are the location {_label(pa)}",
                b.span,
                help="a pair joins two distinct locations",
            )
            return None
        return (pa, pb) if pa <= pb else (pb, pa)

    def _pairs(self, decls: Sequence[LinkDecl | NoflyDecl]) -> list[tuple[Point, Point]]:
        pairs = (self._pair(d.a, d.b) for d in decls)
        return [p for p in pairs if p is not None]

    def _subject(self, name: Name, kind: str) -> bool:
        d = self.decls.get(name.value)
        if d is None:
            self._unknown(name)
            return False
        radio = ("base", "relay", "uav")
        allowed = radio if kind in ("fail", "repair") else ("uav",)
        if d.kind not in allowed:
            what = (
                "a radio node (the base, a relay or a UAV)"
                if kind in ("fail", "repair")
                else "a UAV"
            )
            self.error(
                "E103",
                f"`{kind}` needs {what}, but `{name.value}` is a {d.kind}",
                name.span,
            )
            return False
        return True

    def _events(self, decls: Sequence[EventDecl], horizon: int | None) -> tuple[Event, ...]:
        events: list[Event] = []
        for ev in decls:
            step = ev.step.value
            ok = True
            if step < 0 or (horizon is not None and step > horizon):
                upto = f"0..{horizon}" if horizon is not None else "0 or more"
                self.error("E501", f"event step {step} is outside the steps {upto}", ev.step.span)
                ok = False
            subjects_ok = all([self._subject(s, ev.kind) for s in ev.subjects])
            place: Point | None = None
            pair: tuple[Point, Point] | None = None
            if ev.kind == "divert" and ev.places:
                place = self._place(ev.places[0])
                ok = ok and place is not None
            elif ev.kind in ("block", "unblock") and len(ev.places) == 2:
                pair = self._pair(ev.places[0], ev.places[1])
                ok = ok and pair is not None
            if ok and subjects_ok:
                names = tuple(s.value for s in ev.subjects)
                events.append(Event(step, ev.kind, names, place, pair, ev.span))
        events.sort(key=lambda e: e.step)
        for issue in event_issues(events):
            if issue.code == "E502":
                self.error("E502", issue.message, issue.event.span or Span.point(self.root))
        return tuple(events)


def check(loaded: LoadedLike) -> CheckResult:
    """Check a loaded mission; the loader's diagnostics come first in the result's order.

    When the loader reported an error the statements are incomplete, so the
    semantic checks are skipped rather than reporting consequences of it.
    """
    diags = list(loaded.diagnostics)
    if any(d.is_error for d in diags):
        return CheckResult(None, sort_diagnostics(diags))
    checker = _Checker(loaded.root, loaded.statements)
    mission = checker.run()
    return CheckResult(mission, sort_diagnostics([*diags, *checker.diags]))


def check_statements(root: str, statements: Sequence[Statement]) -> CheckResult:
    """Check statements built in memory (tests, generated missions) as if loaded from ``root``."""
    return check(_Statements(root, tuple(statements), ()))


@dataclass(frozen=True)
class _Statements:
    root: str
    statements: tuple[Statement, ...]
    diagnostics: tuple[Diagnostic, ...]
    sources: Mapping[str, str] = field(default_factory=dict)


def _lost_link(decl: Statement | None) -> str:
    """The ``lost link`` behaviour given, else the default (``return``)."""
    if decl is None:
        return LOST_LINK_BEHAVIOURS[0]
    assert isinstance(decl, LostLinkDecl)
    return decl.behaviour
