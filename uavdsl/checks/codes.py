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
        "Bases, relays, targets, waypoints and UAVs share one namespace (spec section 1). "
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
        "root file (spec section 2). Fragments meant only for `include` may omit it, but "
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
        "Both ranges are required (spec section 2); `sensing range` defaults to the move "
        "range. Reported at the `mission` statement, once per missing range.",
    ),
    Rule(
        "E206",
        "repeated-statement",
        "A statement that may appear once appears twice.",
        _m(*_BASIC, "horizon 20", "horizon 30"),
        _m(*_BASIC, "horizon 30"),
        "`mission`, each `... range`, `horizon` and `optimize` may appear at most once in "
        "a mission, included files counted. The diagnostic points at the repetition and "
        "carries a note at the first occurrence.",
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
        "Neighbours are distinct locations (spec section 3), so a pair from a location to "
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
        "bounds before any waypoint is built.",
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
        "A sound lower bound on `received(t)` under the ideal network of spec section 3: "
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
