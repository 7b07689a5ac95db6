"""The ground truth: the world of docs/world-model.md with its events applied at their steps."""

from __future__ import annotations

from tests.support.missions import tiny_mission
from uavdsl.model import Event
from uavdsl.runtime.truth import GroundTruth


def _line(events, length=4, radio_range=1, relay_at=None, uavs=None, **kw):
    """Locations (0, 0) .. (length, 0) one move apart, the base at 0, the target at the end."""
    return tiny_mission(
        targets={"t1": (length, 0)},
        relays={r: (x, 0) for r, x in (relay_at or {}).items()},
        uavs=uavs or {"u1": "hb"},
        locations=[(x, 0) for x in range(length + 1)],
        radio_range=radio_range,
        move_range=1,
        horizon=10,
        events=events,
        **kw,
    )


def test_fail_takes_a_relay_down_from_its_step_on():
    m = _line([Event(1, "fail", ("r1",))], relay_at={"r1": 1})
    w = GroundTruth(m)
    assert "r1" not in w.state.down
    w.advance({})
    assert w.state.down == frozenset({"r1"})
    assert w.state.events[0].kind == "fail"


def test_repair_brings_it_back():
    m = _line([Event(1, "fail", ("r1",)), Event(3, "repair", ("r1",))], relay_at={"r1": 1})
    w = GroundTruth(m)
    w.advance({})
    w.advance({})
    assert "r1" in w.state.down
    w.advance({})
    assert "r1" not in w.state.down


def test_a_move_to_a_non_neighbour_is_refused_and_the_uav_stays():
    w = GroundTruth(_line([]))
    w.advance({"u1": (2, 0)})
    assert w.state.uavs["u1"].at == (0, 0)
    assert w.state.refused == ("u1",)
    assert w.observe("u1").at == (0, 0)


def test_a_move_over_a_blocked_pair_is_refused_until_unblocked():
    pair = ((0, 0), (1, 0))
    w = GroundTruth(_line([Event(0, "block", pair=pair), Event(2, "unblock", pair=pair)]))
    w.advance({"u1": (1, 0)})
    assert w.state.uavs["u1"].at == (0, 0) and w.state.refused == ("u1",)
    w.advance({"u1": (1, 0)})
    assert w.state.uavs["u1"].at == (0, 0)
    w.advance({"u1": (1, 0)})
    assert w.state.uavs["u1"].at == (1, 0)


def test_abort_stops_the_uav_with_its_radio_up():
    w = GroundTruth(_line([Event(1, "abort", ("u1",))]))
    w.advance({"u1": (1, 0)})
    w.advance({"u1": (2, 0)})
    s = w.state.uavs["u1"]
    assert (s.at, s.status, s.radio) == ((1, 0), "aborted", True)


def test_lose_stops_the_uav_takes_its_radio_and_its_camera():
    w = GroundTruth(_line([Event(1, "lose", ("u1",))], length=1))
    w.advance({"u1": (1, 0)})
    s = w.state.uavs["u1"]
    assert (s.at, s.status, s.radio) == ((1, 0), "lost", False)
    assert s.pictures == frozenset()  # standing at t1, but a lost UAV takes no picture
    assert "u1" in w.state.down


def test_divert_flies_a_shortest_path_then_stays():
    w = GroundTruth(_line([Event(0, "divert", ("u1",), place=(3, 0))]))
    for _ in range(5):
        w.advance({"u1": (0, 0)})  # the controller's intents no longer count
    assert w.state.uavs["u1"].at == (3, 0)
    assert w.state.uavs["u1"].status == "diverted"


def test_pictures_reach_the_base_through_contact():
    w = GroundTruth(_line([], length=2, radio_range=2))
    w.advance({"u1": (1, 0)})
    w.advance({"u1": (2, 0)})
    assert w.state.base_pictures == frozenset({"t1"})
    assert w.recorder.metrics().length == 2


def test_observation_reports_contact_sensing_and_base_pictures_only_in_contact():
    m = _line([], length=4, radio_range=1, uavs={"u1": "hb", "u2": "hb"}, sensing_range=1)
    w = GroundTruth(m)
    for p in [(1, 0), (2, 0), (3, 0)]:
        w.advance({"u1": p})
    o = w.observe("u1")
    assert o.at == (3, 0) and o.radio
    assert o.in_contact == frozenset()
    assert o.base_pictures is None
    assert o.sensed == ((2, 0), (3, 0), (4, 0))
    assert o.seen == ()
    o2 = w.observe("u2")
    assert o2.in_contact == frozenset({"hb"})
    assert o2.base_pictures == frozenset()
