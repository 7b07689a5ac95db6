"""Seeded scenario families: ``uavdsl generate`` writes missions as text, never through the grammar.

A generated mission is a pure function of its :class:`FamilyParameters`, the
suite's seed and its index in the suite (:func:`generate_mission`), so that
``--count 20`` is the first 20 files of ``--count 100`` and the same arguments
always give the same bytes. Every mission validates and lints cleanly (tested
over hundreds of seeds in ``tests/evaluate/test_generate.py``).

The layout, in grid units (``docs/evaluation.md``, "Generator"):

- the base at ``(0, 0)``, a waypoint lattice of step 3 over the area, move
  range 3, radio range 6, every UAV starting at the base;
- relays (``sparse``: 2-3, ``dense``: 5-7) grown as a chain of radio links
  from the base into the near part of the area (``x + y`` at most 40% of
  ``W + H``), so that the far corner lies beyond the relays' reach;
- targets: a share ``beyond`` of them (rounded) out of radio range of every
  fixed node linked to the base (the radio matters there: a picture must be
  flown or bridged back), the others within it;
- failures: scripted events drawn in step order and kept consistent (a relay
  fails only while up and is repaired only after it failed; UAVs abort or are
  lost, never all of them), so the suite files are the whole experiment;
- ``network unreliable``: the network statements of the unreliable network
  (bandwidth, loss, picture size, background traffic).
"""

from __future__ import annotations

import hashlib
import math
import random
from collections.abc import Iterator
from dataclasses import dataclass

__all__ = [
    "GENERATOR_VERSION",
    "RELAY_DENSITIES",
    "FamilyParameters",
    "GeneratedMission",
    "generate_mission",
    "generate_suite",
]

GENERATOR_VERSION = 1
"""Bumped whenever the same arguments would give different files."""

RELAY_DENSITIES = ("none", "sparse", "dense")
NETWORKS = ("ideal", "unreliable")

STEP = 3
"""Lattice step; also the move range, so UAVs move between lattice neighbours."""
MOVE_RANGE = 3
RADIO_RANGE = 6
RELAY_COUNTS = {"none": (0, 0), "sparse": (2, 3), "dense": (5, 7)}
NEAR_SHARE = 0.4
"""Relays stand where ``x + y <= NEAR_SHARE * (W + H)``: the far corner stays out of reach."""

Point = tuple[int, int]


@dataclass(frozen=True)
class FamilyParameters:
    """The parameters of one scenario family (``uavdsl generate``'s options)."""

    size: tuple[int, int] = (12, 12)
    uavs: tuple[int, int] = (1, 2)
    targets: tuple[int, int] = (2, 3)
    relays: str = "sparse"
    failures: tuple[int, int] = (0, 2)
    network: str = "ideal"
    beyond: float = 0.5
    """Share of the targets placed beyond the reach of the base and relays."""

    def __post_init__(self) -> None:
        w, h = self.size
        if w < STEP * 2 or h < STEP * 2 or w > 60 or h > 60:
            raise ValueError(f"size must be between 6 and 60 in each direction, not {w},{h}")
        for label, (lo, hi), top in (
            ("uavs", self.uavs, 4),
            ("targets", self.targets, 6),
            ("failures", self.failures, 6),
        ):
            least = 0 if label == "failures" else 1
            if not least <= lo <= hi <= top:
                raise ValueError(f"{label} must be a range A..B with {least} <= A <= B <= {top}")
        if self.relays not in RELAY_DENSITIES:
            raise ValueError(f"relays must be one of {', '.join(RELAY_DENSITIES)}")
        if self.network not in NETWORKS:
            raise ValueError(f"network must be one of {', '.join(NETWORKS)}")
        if not 0.0 <= self.beyond <= 1.0:
            raise ValueError("the share of targets beyond reach must be between 0 and 1")

    def describe(self) -> str:
        """The options that reproduce this family, as one line."""
        w, h = self.size
        return (
            f"--size {w},{h} --uavs {_span(self.uavs)} --targets {_span(self.targets)} "
            f"--relays {self.relays} --failures {_span(self.failures)} "
            f"--network {self.network} --beyond {self.beyond:g}"
        )


@dataclass(frozen=True)
class GeneratedMission:
    """One generated mission: its file name and its text."""

    name: str
    filename: str
    text: str


def _span(r: tuple[int, int]) -> str:
    return f"{r[0]}..{r[1]}"


def _rng(seed: int, index: int) -> random.Random:
    digest = hashlib.sha256(f"uavdsl-generate/{GENERATOR_VERSION}:{seed}:{index}".encode())
    return random.Random(int.from_bytes(digest.digest()[:8], "big"))


def _d2(a: Point, b: Point) -> int:
    return (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2


def _area(w: int, h: int) -> list[Point]:
    return [(x, y) for x in range(w + 1) for y in range(h + 1)]


def _relays(rng: random.Random, p: FamilyParameters, w: int, h: int) -> list[Point]:
    lo, hi = RELAY_COUNTS[p.relays]
    count = rng.randint(lo, hi)
    near = NEAR_SHARE * (w + h)
    fixed: list[Point] = [(0, 0)]
    relays: list[Point] = []
    candidates = [q for q in _area(w, h) if q[0] + q[1] <= near]
    for _ in range(count):
        # A new relay is linked to one already placed, far enough from all to extend the reach.
        options = [
            q
            for q in candidates
            if any((RADIO_RANGE - 2) ** 2 <= _d2(q, f) <= RADIO_RANGE**2 for f in fixed)
            and all(_d2(q, f) >= 9 for f in fixed)
        ]
        if not options:
            break
        q = rng.choice(options)
        relays.append(q)
        fixed.append(q)
    return relays


def _nearest_lattice(q: Point, w: int, h: int) -> Point:
    return (
        min(round(q[0] / STEP) * STEP, w - w % STEP),
        min(round(q[1] / STEP) * STEP, h - h % STEP),
    )


def _targets(
    rng: random.Random, p: FamilyParameters, w: int, h: int, fixed: list[Point]
) -> list[Point]:
    count = rng.randint(*p.targets)
    beyond = round(p.beyond * count)
    taken = set(fixed)

    def in_reach(q: Point) -> bool:
        return any(_d2(q, f) <= RADIO_RANGE**2 for f in fixed)

    far = [q for q in _area(w, h) if not in_reach(q)]
    near = [q for q in _area(w, h) if in_reach(q) and _d2(q, (0, 0)) >= STEP**2]
    out: list[Point] = []
    for i in range(count):
        pool = far if i < beyond and far else near
        pool = [q for q in pool if q not in taken]
        if not pool:
            pool = [q for q in _area(w, h) if q not in taken]
        q = rng.choice(pool)
        taken.add(q)
        out.append(q)
    return out


def _horizon(targets: list[Point], w: int, h: int, failures: int) -> int:
    """Generous enough for one UAV to visit every target and fly home along the lattice."""
    here: Point = (0, 0)
    todo = list(targets)
    steps = 0
    while todo:
        nxt = min(todo, key=lambda q: (abs(q[0] - here[0]) + abs(q[1] - here[1]), q))
        todo.remove(nxt)
        steps += math.ceil((abs(nxt[0] - here[0]) + abs(nxt[1] - here[1])) / STEP) + 1
        here = nxt
    steps += math.ceil((here[0] + here[1]) / STEP) + 1
    return steps + 4 + 2 * failures


def _events(
    rng: random.Random, count: int, relays: list[str], uavs: list[str], horizon: int
) -> list[str]:
    """Scripted failures, each consistent with the events before it (no E502, no W106)."""
    last = max(2, horizon // 2)
    steps = sorted(rng.randint(1, last) for _ in range(count))
    down: dict[str, int] = {}
    gone: set[str] = set()  # UAVs that aborted or were lost
    lines: list[str] = []
    for step in steps:
        kinds = []
        up = [r for r in relays if r not in down]
        if up:
            kinds += ["fail", "fail"]
        if any(s < step for s in down.values()):
            kinds.append("repair")
        if len(gone) < len(uavs) - 1:
            kinds += ["abort", "lose"]
        if not kinds:
            continue
        kind = rng.choice(kinds)
        if kind == "fail":
            chosen = sorted(rng.sample(up, rng.randint(1, min(2, len(up)))))
            for r in chosen:
                down[r] = step
        elif kind == "repair":
            chosen = [rng.choice(sorted(r for r, s in down.items() if s < step))]
            del down[chosen[0]]
        else:
            chosen = [rng.choice([u for u in uavs if u not in gone])]
            gone.add(chosen[0])
        lines.append(f"at step {step}: {kind} {', '.join(chosen)}")
    return lines


def _network_lines(rng: random.Random, relays: list[str]) -> list[str]:
    low = rng.choice((0, 5, 10))
    high = rng.choice((20, 30, 40))
    lines = [
        f"network bandwidth {rng.randint(1, 3)}",
        f"network loss {low}% to {high}%",
        f"picture size {rng.randint(1, 3)}",
    ]
    if relays:
        lines.append(f"traffic {rng.choice(relays)} -> hb rate 1")
    return lines


def generate_mission(params: FamilyParameters, seed: int, index: int) -> GeneratedMission:
    """Mission ``index`` of the suite with ``seed``: the same inputs give the same text."""
    rng = _rng(seed, index)
    w, h = params.size
    relay_points = _relays(rng, params, w, h)
    relays = [f"r{i + 1}" for i in range(len(relay_points))]
    target_points = _targets(rng, params, w, h, [(0, 0), *relay_points])
    n_uavs = rng.randint(*params.uavs)
    uavs = [f"u{i + 1}" for i in range(n_uavs)]
    n_failures = rng.randint(*params.failures)
    horizon = _horizon(target_points, w, h, n_failures)
    events = _events(rng, n_failures, relays, uavs, horizon)
    name = f"gen_s{seed}_{index:04d}"
    lattice_w, lattice_h = _nearest_lattice((w, h), w, h)
    lines = [
        f"# Generated by `uavdsl generate` (generator version {GENERATOR_VERSION}): "
        f"seed {seed}, mission {index}",
        f"# Family: {params.describe()}",
        f"mission {name}",
        f'  "{n_uavs} UAVs, {len(target_points)} targets, {len(relays)} relays, '
        f'{len(events)} scripted failures"',
        "",
        f"radio range {RADIO_RANGE}",
        f"move range {MOVE_RANGE}",
        f"horizon {horizon}",
        "",
        "base hb at (0, 0)",
    ]
    lines += [f"relay {r} at ({x}, {y})" for r, (x, y) in zip(relays, relay_points, strict=True)]
    lines += [f"target t{i + 1} at ({x}, {y})" for i, (x, y) in enumerate(target_points)]
    lines.append(f"waypoints from (0, 0) to ({lattice_w}, {lattice_h}) step {STEP}")
    lines += [f"uav {u} at hb" for u in uavs]
    if params.network == "unreliable":
        lines += ["", *_network_lines(rng, relays)]
    if events:
        lines += ["", *events]
    return GeneratedMission(name=name, filename=f"{name}.mission", text="\n".join(lines) + "\n")


def generate_suite(params: FamilyParameters, seed: int, count: int) -> Iterator[GeneratedMission]:
    """Missions ``0 .. count-1`` of the suite with ``seed``."""
    for index in range(count):
        yield generate_mission(params, seed, index)
