"""The catalogue entries of stage 2: semantic errors (E1xx-E6xx) and lint warnings (W1xx).

Each :class:`~uavdsl.diagnostics.Rule` carries a bad and a good example; the
examples are complete missions so that the docs can show them verbatim and the
tests can run them (``tests/checks/test_codes.py`` checks that every ``bad``
example triggers its own code and every ``good`` one does not).
"""

from __future__ import annotations

from uavdsl.diagnostics import Rule

__all__ = ["RULES"]

_HEAD = "mission m\nradio range 7\nmove range 3\n"
"""The lines every example mission starts with."""


def _m(*lines: str) -> str:
    """A complete example mission: the common head followed by ``lines``."""
    return _HEAD + "".join(line + "\n" for line in lines)


_BASIC = ("base hb at (0, 0)", "target t1 at (3, 0)", "uav u1 at hb")

RULES: tuple[Rule, ...] = (
    Rule(
        "E101",
        "duplicate-name",
        "A name is declared twice; names are unique across all kinds of object.",
        _m("base hb at (0, 0)", "target t1 at (3, 0)", "relay t1 at (0, 3)", "uav u1 at hb"),
        _m("base hb at (0, 0)", "target t1 at (3, 0)", "relay r1 at (0, 3)", "uav u1 at hb"),
        "Bases, relays, targets, waypoints and UAVs share one namespace (docs/language.md). "
        "The diagnostic points at the second declaration and carries a note at the first.",
    ),
    Rule(
        "E102",
        "unknown-name",
        "A name is used that no statement declares.",
        _m("base hb at (0, 0)", "target t1 at (3, 0)", "uav u1 at bh"),
        _m(*_BASIC),
        "Every name used as a place or as the subject of an event must be declared "
        "somewhere in the mission (or in an included file). The help line suggests the "
        "closest declared name.",
    ),
    Rule(
        "E103",
        "wrong-kind",
        "An event names an object of a kind it cannot apply to.",
        _m(*_BASIC, "at step 3: fail t1"),
        _m(*_BASIC, "relay r1 at (0, 3)", "at step 3: fail r1"),
        "`fail` and `repair` apply to radio nodes (the base, relays and UAVs); `abort`, "
        "`lose` and `divert` apply to UAVs only.",
    ),
    Rule(
        "E201",
        "missing-mission",
        "The file does not start with a `mission NAME` statement.",
        "radio range 7\nmission m\nmove range 3\n" + "".join(s + "\n" for s in _BASIC),
        _m(*_BASIC),
        "The `mission` statement is required and must be the first statement of the "
        "root file (docs/language.md). Fragments meant only for `include` may omit it, but "
        "then they cannot be checked on their own.",
    ),
    Rule(
        "E202",
        "base-count",
        "A mission needs exactly one base.",
        _m("base hb at (0, 0)", "base hq at (6, 0)", "target t1 at (3, 0)", "uav u1 at hb"),
        _m(*_BASIC),
        "Missing bases are reported at the `mission` statement; extra bases at their own "
        "declaration, with a note at the first one.",
    ),
    Rule(
        "E203",
        "no-target",
        "A mission needs at least one target.",
        _m("base hb at (0, 0)", "uav u1 at hb"),
        _m(*_BASIC),
        "Without a target there is nothing to photograph and the goal is empty.",
    ),
    Rule(
        "E204",
        "no-uav",
        "A mission needs at least one UAV.",
        _m("base hb at (0, 0)", "target t1 at (3, 0)"),
        _m(*_BASIC),
    ),
    Rule(
        "E205",
        "missing-range",
        "`radio range` or `move range` is missing.",
        "mission m\nradio range 7\n" + "".join(s + "\n" for s in _BASIC),
        _m(*_BASIC),
        "Both ranges are required (docs/language.md); `sensing range` defaults to the move "
        "range. Reported at the `mission` statement, once per missing range.",
    ),
    Rule(
        "E206",
        "repeated-statement",
        "A statement that may appear once appears twice.",
        _m(*_BASIC, "horizon 20", "horizon 30"),
        _m(*_BASIC, "horizon 30"),
        "`mission`, each `... range`, `horizon` and `optimize` may appear at most once in "
        "a mission, included files counted (and so may `origin`, `cell`, `altitude`, "
        "`step duration`, `lost link` and `share plans`). The diagnostic points at the "
        "repetition and carries a note at the first occurrence.",
    ),
    Rule(
        "E301",
        "not-positive",
        "A range, a lattice step or the horizon is zero or negative.",
        _m(*_BASIC, "horizon 0"),
        _m(*_BASIC, "horizon 10"),
    ),
    Rule(
        "E302",
        "bad-lattice",
        "A `waypoints` lattice has an end before its start, or an end the step cannot reach.",
        _m(*_BASIC, "waypoints from (0, 0) to (10, 9) step 3"),
        _m(*_BASIC, "waypoints from (0, 0) to (9, 9) step 3"),
        "Bounds are inclusive, so the end must be the start plus a whole number of steps "
        "in each axis (an end of (10, 9) with step 3 is refused rather than silently "
        "truncated to (9, 9)); the help line names the nearest reachable end. An end "
        "smaller than the start in either axis is an error too.",
    ),
    Rule(
        "E303",
        "bad-objective",
        "`optimize` names an unknown objective or the same objective twice.",
        _m(*_BASIC, "optimize length, stalenes"),
        _m(*_BASIC, "optimize length, staleness"),
        "The objectives are `length` and `staleness`. Listing only one is allowed: the "
        "other one follows it (`optimize staleness` means `optimize staleness, length`).",
    ),
    Rule(
        "E401",
        "not-a-location",
        "A place that must be a location is a coordinate where nothing stands, or a UAV.",
        _m(*_BASIC, "uav u2 at (1, 1)"),
        _m(*_BASIC, "uav u2 at (3, 0)"),
        "Locations are the base, the relays, the targets and the waypoints (named or from "
        "a lattice). UAV starts, `link` and `nofly` ends, `divert` destinations and "
        "`block` pairs must be locations; objects may be declared at a coordinate (which "
        "makes it a location) or at the name of another fixed object, never at a UAV.",
    ),
    Rule(
        "E402",
        "placement-cycle",
        "Objects placed at each other's names form a cycle, so none has a position.",
        _m("base hb at (0, 0)", "target t1 at w1", "waypoint w1 at t1", "uav u1 at hb"),
        _m("base hb at (0, 0)", "target t1 at w1", "waypoint w1 at (3, 0)", "uav u1 at hb"),
        "Reported once per cycle, at the member declared first, with notes at the others.",
    ),
    Rule(
        "E403",
        "same-location-pair",
        "A `link`, `nofly`, `block` or `unblock` pair names the same location twice.",
        _m(*_BASIC, "link hb -- (0, 0)"),
        _m(*_BASIC, "link hb -- t1"),
        "Neighbours are distinct locations (docs/world-model.md), so a pair from a location to "
        "itself means nothing and is refused.",
    ),
    Rule(
        "E501",
        "event-step-out-of-range",
        "An event's step is not between 0 and the horizon.",
        _m(*_BASIC, "relay r1 at (0, 3)", "horizon 10", "at step 12: fail r1"),
        _m(*_BASIC, "relay r1 at (0, 3)", "horizon 10", "at step 8: fail r1"),
        "Steps run from 0 to the horizon (50 unless `horizon` says otherwise); an event "
        "outside that range could never happen.",
    ),
    Rule(
        "E502",
        "contradictory-event",
        "An event undoes something that has not happened: a repair or unblock too early.",
        _m(*_BASIC, "relay r1 at (0, 3)", "at step 4: repair r1"),
        _m(*_BASIC, "relay r1 at (0, 3)", "at step 2: fail r1", "at step 4: repair r1"),
        "`repair X` at step N needs `X` to be down at N: failed (or, for the base and "
        "relays, never repaired since) at an earlier step. A lost UAV is destroyed and "
        "cannot be repaired. `unblock A -- B` needs the pair to be blocked at an earlier "
        "step. These are errors rather than warnings because the author's timeline is "
        "self-contradictory; redundant events that merely do nothing are warning W106.",
    ),
    Rule(
        "E601",
        "limit-exceeded",
        "A number or a count is beyond a documented limit of `uavdsl.limits`.",
        _m(*_BASIC, "horizon 5000"),
        _m(*_BASIC, "horizon 500"),
        "Coordinates beyond MAX_ABS_COORDINATE, ranges beyond MAX_RANGE, a horizon "
        "beyond MAX_HORIZON, more than MAX_UAVS UAVs, more than MAX_LOCATIONS locations "
        "or more than MAX_STATEMENTS statements, or lattices generating more than "
        "MAX_LATTICE_POINTS points in total. Lattice sizes are computed from their "
        "bounds before any waypoint is built. `simulate` also refuses, at the last UAV's "
        "declaration, a mission whose agents would ground more than MAX_AGENT_CELLS "
        "(agent, UAV, location, step) cells.",
    ),
    Rule(
        "W101",
        "unreachable-target",
        "No UAV can reach a target through neighbour pairs.",
        _m(*_BASIC, "target t2 at (9, 9)"),
        _m(*_BASIC, "target t2 at (9, 9)", "waypoints from (0, 0) to (9, 9) step 3"),
        "A breadth-first search from every UAV start over the neighbour graph (move range, "
        "`link` and `nofly`) never meets the target's location, so no plan exists.",
    ),
    Rule(
        "W102",
        "isolated-relay",
        "A relay can never be in radio contact with any UAV.",
        _m(*_BASIC, "relay r1 at (40, 40)"),
        _m(*_BASIC, "relay r1 at (0, 6)"),
        "No location any UAV can reach lies within radio range of the relay or of the "
        "relays linked to it by the radio range, so it can never carry a picture.",
    ),
    Rule(
        "W103",
        "colocated-objects",
        "Two objects stand at the same location in a way that looks unintended.",
        _m(*_BASIC, "relay r1 at (3, 0)"),
        _m(*_BASIC, "relay r1 at (0, 6)"),
        "Warned pairs: two targets, a relay and a target, a relay and the base, two relays, "
        "the base and a target. Intended (never warned): a UAV anywhere (several UAVs at "
        "the base is the usual start), and named waypoints on any location (naming a "
        "lattice point or another object's location is how one refers to it).",
    ),
    Rule(
        "W104",
        "undeliverable",
        "Even an optimistic bound says a target's picture cannot reach the base in time.",
        _m(*_BASIC, "target t2 at (9, 0)", "horizon 2", "waypoint w1 at (6, 0)"),
        _m(*_BASIC, "target t2 at (9, 0)", "horizon 4", "waypoint w1 at (6, 0)"),
        "A sound lower bound on `received(t)` under the ideal network of docs/world-model.md: "
        "the earliest step a UAV can stand at the target, and the earliest step any UAV can "
        "be within radio range of the base or of a relay statically linked to it; with a "
        "single UAV, the time to fly from the target into that range as well. The warning "
        "fires only when this bound exceeds the horizon, so a mission the aware planner can "
        "solve is never warned.",
    ),
    Rule(
        "W105",
        "unused-waypoint",
        "A named waypoint can never be visited by any UAV.",
        _m(*_BASIC, "waypoint w1 at (20, 20)"),
        _m(*_BASIC, "waypoint w1 at (6, 0)"),
        "No chain of neighbour pairs leads from any UAV start to the waypoint, so it can "
        "neither be part of a path nor be reached by a `divert`. Waypoints generated by a "
        "lattice are not warned about.",
    ),
    Rule(
        "W106",
        "event-without-effect",
        "An event changes nothing: its subject is already in the state it asks for.",
        _m(*_BASIC, "relay r1 at (0, 3)", "at step 2: fail r1", "at step 4: fail r1"),
        _m(*_BASIC, "relay r1 at (0, 3)", "at step 2: fail r1", "at step 4: repair r1"),
        "A `fail` of a node that is already down, an `abort` of a UAV already aborted, any "
        "event about a UAV after it was lost (other than `repair`, which is E502), a "
        "`block` of a pair already blocked, and a `block` of two locations that are not a "
        "neighbour pair.",
    ),
)

_GEO = ("origin 47.397742, 8.545594", "cell 25 m")
"""A geo-reference that the geo examples below build on (docs/export.md)."""

RULES += (
    # -- geo-reference (docs/export.md): E801-E805, W801-W803 --------------------------
    Rule(
        "E801",
        "bad-latitude",
        "The latitude of `origin` is outside -90..90 degrees.",
        _m(*_BASIC, "origin 147.397742, 8.545594", "cell 25 m"),
        _m(*_BASIC, *_GEO),
        "`origin LAT, LON` takes WGS84 decimal degrees, latitude first (north positive). "
        "When the two numbers look swapped, the help line shows them the other way round.",
    ),
    Rule(
        "E802",
        "bad-longitude",
        "The longitude of `origin` is outside -180..180 degrees.",
        _m(*_BASIC, "origin 47.397742, 208.545594", "cell 25 m"),
        _m(*_BASIC, *_GEO),
        "Longitudes are east positive, from -180 to 180 degrees inclusive.",
    ),
    Rule(
        "E803",
        "bad-measure",
        "A cell size, altitude or step duration is zero, negative or beyond its limit.",
        _m(*_BASIC, "origin 47.397742, 8.545594", "cell 0 m"),
        _m(*_BASIC, *_GEO),
        "`cell` must be greater than 0 m and at most 100 000 m, `altitude` greater than "
        "0 m and at most 10 000 m (above the base), `step duration` greater than 0 s and "
        "at most 86 400 s. Decimals are allowed (`cell 12.5 m`).",
    ),
    Rule(
        "E804",
        "bad-unit",
        "A cell size, altitude or step duration has no unit, or the wrong one.",
        _m(*_BASIC, "origin 47.397742, 8.545594", "cell 25"),
        _m(*_BASIC, *_GEO),
        "`cell` and `altitude` are in metres (`m`), `step duration` in seconds (`s`). The "
        "help line shows the statement written right; for a unit it knows (`km`, `ft`, "
        "`min`, ...) it converts the number, so `cell 0.5 km` gets `cell 500 m`.",
    ),
    Rule(
        "E805",
        "origin-without-cell",
        "The mission has an `origin` but no `cell`.",
        _m(*_BASIC, "origin 47.397742, 8.545594"),
        _m(*_BASIC, *_GEO),
        "Without the size of a grid unit there is no way to place the grid's points on "
        "Earth, so `cell N m` is required with `origin` (docs/export.md).",
    ),
    Rule(
        "W801",
        "step-too-short",
        "One step is too short for a multirotor to make the mission's longest move.",
        _m(*_BASIC, *_GEO[:1], "cell 100 m", "step duration 10 s"),
        _m(*_BASIC, *_GEO[:1], "cell 100 m", "step duration 20 s"),
        "The longest neighbour move (at most the move range, unless a `link` is "
        "longer) times the cell size, divided by the step duration, is the speed a UAV "
        "needs to keep the plan's timing. Above 20 m/s (a brisk cruise for a survey "
        "multirotor) the plan is probably not flyable as timed; the help line names a step "
        "duration that brings it to 20 m/s.",
    ),
    Rule(
        "W802",
        "geo-without-origin",
        "`cell`, `altitude` or `step duration` is given without `origin`.",
        _m(*_BASIC, "cell 25 m"),
        _m(*_BASIC, *_GEO),
        "These statements only matter for a mission placed on Earth (export, metres on the "
        "map); without `origin` they are ignored.",
    ),
    Rule(
        "W803",
        "beyond-accurate-radius",
        "A location is more than 20 km from the origin, where coordinates lose accuracy.",
        _m(
            *_BASIC,
            *_GEO[:1],
            "cell 2000 m",
            "step duration 300 s",
            "target t2 at (12, 0)",
            "waypoints from (0, 0) to (12, 0) step 3",
        ),
        _m(
            *_BASIC,
            *_GEO[:1],
            "cell 1000 m",
            "step duration 150 s",
            "target t2 at (12, 0)",
            "waypoints from (0, 0) to (12, 0) step 3",
        ),
        "Grid points are converted to latitude and longitude on a local tangent plane of the "
        "WGS84 ellipsoid, accurate to 0.1 m within 20 km of the origin (docs/export.md). "
        "Farther out the error grows with the cube of the distance.",
    ),
)

# -- the unreliable network (docs/network.md): E7xx errors, W2xx warnings ---------------

_NET = ("relay r1 at (0, 6)",)
_SATURATE = ("network bandwidth 1", "traffic r1 -> hb rate 2", "traffic u1 -> hb rate 2")

RULES += (
    Rule(
        "E701",
        "bad-percentage",
        "A percentage is outside 0..100 or is not written as `A%` or `A.B%`.",
        _m(*_BASIC, "network loss 5% to 140%"),
        _m(*_BASIC, "network loss 5% to 40%"),
        "The loss of `network loss A% to B%` is a probability: each percentage is a number "
        "from 0 to 100, an integer or with a decimal point (`2.5%`), written without spaces.",
    ),
    Rule(
        "E702",
        "loss-decreasing",
        "The loss at the radio range is lower than the loss at distance 0.",
        _m(*_BASIC, "network loss 40% to 5%"),
        _m(*_BASIC, "network loss 5% to 40%"),
        "`network loss A% to B%` makes the loss of a message over a link grow linearly with "
        "the link's length, from A% at distance 0 to B% at the radio range. A signal does not "
        "get more reliable with distance, so B must be at least A; write the same percentage "
        "twice for a loss that does not depend on distance.",
    ),
    Rule(
        "E703",
        "unknown-priority",
        "`network priority` names a discipline that does not exist.",
        _m(*_BASIC, "network priority fast"),
        _m(*_BASIC, "network priority fifo"),
        "The disciplines are `mission` (the default: every node sends picture messages "
        "before background ones, pictures the base lacks first, oldest first) and `fifo` "
        "(every link serves messages in arrival order).",
    ),
    Rule(
        "E704",
        "flow-endpoint-kind",
        "A `traffic` flow starts or ends at an object that has no radio.",
        _m(*_BASIC, "traffic t1 -> hb rate 1"),
        _m(*_BASIC, *_NET, "traffic r1 -> hb rate 1"),
        "Background traffic flows between radio nodes: the base, the relays and the UAVs. "
        "Targets and waypoints are locations, not nodes. An unknown name is E102.",
    ),
    Rule(
        "E705",
        "flow-to-itself",
        "A `traffic` flow goes from a node to itself.",
        _m(*_BASIC, *_NET, "traffic r1 -> r1 rate 1"),
        _m(*_BASIC, *_NET, "traffic r1 -> hb rate 1"),
        "A flow to itself would cross no link and load nothing; it is almost certainly a "
        "typing mistake for another node.",
    ),
    Rule(
        "E706",
        "flow-interval-reversed",
        "A `traffic` flow's active interval ends before it starts.",
        _m(*_BASIC, *_NET, "traffic r1 -> hb rate 1 from step 9 to step 3"),
        _m(*_BASIC, *_NET, "traffic r1 -> hb rate 1 from step 3 to step 9"),
        "`from step N to step M` is inclusive and needs N <= M. A step outside 0..horizon is "
        "E501, a rate of 0 is E301, a repeated `network` setting is E206.",
    ),
    Rule(
        "W201",
        "base-saturated",
        "Background traffic fills every link the base can have, so under `fifo` no picture "
        "can get through.",
        _m(*_BASIC, *_NET, *_SATURATE, "network priority fifo"),
        _m(*_BASIC, *_NET, *_SATURATE, "network priority mission"),
        "Under `network priority fifo` a link serves its messages in arrival order. The base "
        "can link only to the relays within radio range of it and to the UAVs. When each of "
        "them is the source of flows to the base, active at every step, that send more than "
        "the bandwidth, every link into the base is saturated: the queues grow without end and "
        "a picture waits behind them forever. The `mission` priority sends pictures first and "
        "is not warned about. (Flows routed over several hops are not counted, so the warning "
        "never fires on a mission where pictures can get through.)",
    ),
    Rule(
        "W202",
        "total-loss",
        "Every message over every link is lost: no picture can ever be shared.",
        _m(*_BASIC, "network loss 100% to 100%"),
        _m(*_BASIC, "network loss 10% to 100%"),
        "With `network loss 100% to 100%` no message crosses any link, not even between nodes "
        "at the same location, so no picture ever reaches the base and the mission fails in "
        "simulation. Lower the loss at short distances.",
    ),
)
