"""The world of docs/world-model.md, one rule per test, evaluated in the real (aware) world."""

from __future__ import annotations

import pytest

from tests.support.missions import line_mission, tiny_mission
from uavdsl.world.contact import contact_groups, group_index, linked_pairs
from uavdsl.world.metrics import evaluate, location_at


def walk(*xs: int) -> tuple[tuple[int, int], ...]:
    """A path along the x axis of a line mission."""
    return tuple((x, 0) for x in xs)


def test_a_picture_is_taken_at_step_0_when_starting_at_a_target():
    m = tiny_mission(targets={"t1": (0, 0)}, uavs={"u1": "hb"})
    metrics = evaluate(m, {}).metrics
    assert metrics.targets["t1"].taken == 0
    assert metrics.targets["t1"].received == 0
    assert metrics.length == 0


def test_a_picture_is_taken_at_every_visit_but_taken_is_the_first():
    m = line_mission(3, targets={"t1": 2}, radio_range=1)
    ev = evaluate(m, {"u1": walk(0, 1, 2, 1, 2, 1, 0)}, stop_at_goal=False)
    assert ev.metrics.targets["t1"].taken == 2
    assert ev.states[4].holdings["u1"] == frozenset({"t1"})


def test_staleness_is_zero_when_the_taker_is_in_contact_with_the_base():
    m = line_mission(3, targets={"t1": 2}, radio_range=2)
    metrics = evaluate(m, {"u1": walk(0, 1, 2)}).metrics
    assert (metrics.targets["t1"].taken, metrics.targets["t1"].received) == (2, 2)
    assert metrics.staleness == 0


def test_staleness_counts_the_steps_until_the_base_has_the_picture():
    m = line_mission(4, targets={"t1": 4}, radio_range=1)
    metrics = evaluate(m, {"u1": walk(0, 1, 2, 3, 4, 3, 2, 1)}).metrics
    # Taken at 4; at 7 the UAV is at x=1, within range 1 of the base.
    assert metrics.targets["t1"].received == 7
    assert metrics.staleness == 3


def test_pictures_are_shared_through_a_chain_of_relays():
    m = line_mission(6, targets={"t1": 6}, relays={"r1": 2, "r2": 4}, radio_range=2)
    ev = evaluate(m, {"u1": walk(0, 1, 2, 3, 4, 5, 6)})
    assert ev.metrics.targets["t1"].received == 6
    assert ev.states[6].base_contacts == frozenset({"r1", "r2", "u1"})
    assert ev.states[6].holdings["r1"] == frozenset({"t1"})


def test_a_uav_can_bridge_another_uav_to_the_base():
    m = line_mission(4, targets={"t1": 4}, uavs=("u1", "u2"), radio_range=2)
    bridged = evaluate(m, {"u1": walk(0, 1, 2, 3, 4), "u2": walk(0, 1, 2)}).metrics
    alone = evaluate(m, {"u1": walk(0, 1, 2, 3, 4), "u2": walk(0)}).metrics
    assert bridged.targets["t1"].received == 4
    assert alone.targets["t1"].received is None


def test_down_nodes_are_not_linked():
    m = line_mission(6, targets={"t1": 6}, relays={"r1": 2, "r2": 4}, radio_range=2)
    up = frozenset({"hb", "r1", "u1"})
    ev = evaluate(m, {"u1": walk(0, 1, 2, 3, 4, 5, 6)}, up=up)
    assert ev.metrics.targets["t1"].received is None
    at_6 = {"u1": (6, 0)}
    assert ("r2", "u1") not in linked_pairs(m, at_6, up)
    assert ("r2", "u1") in linked_pairs(m, at_6)
    groups = contact_groups(m, at_6, up)
    assert frozenset({"r2"}) in groups


def test_a_down_uav_still_takes_pictures_but_shares_none():
    m = line_mission(2, targets={"t1": 1}, radio_range=2)
    ev = evaluate(m, {"u1": walk(0, 1)}, up=frozenset({"hb"}))
    assert ev.metrics.targets["t1"].taken == 1
    assert ev.metrics.targets["t1"].received is None


def test_nodes_never_lose_pictures():
    # u1 leaves t1's picture at the isolated relay r1; u2 picks it up later.
    m = line_mission(4, targets={"t1": 4}, relays={"r1": 4}, uavs=("u1", "u2"), radio_range=0)
    paths = {"u1": walk(0, 1, 2, 3, 4, 3, 2, 1, 0), "u2": walk(0, 0, 0, 0, 0, 0)}
    ev = evaluate(m, paths, stop_at_goal=False)
    for s in range(4, len(ev.states)):
        assert ev.states[s].holdings["r1"] == frozenset({"t1"})
        assert ev.states[s].holdings["u1"] == frozenset({"t1"})
    assert ev.metrics.targets["t1"].received == 8


def test_pictures_left_at_a_relay_can_be_fetched_by_another_uav():
    m = line_mission(4, targets={"t1": 4}, relays={"r1": 4}, uavs=("u1", "u2"), radio_range=0)
    paths = {"u1": walk(0, 1, 2, 3, 4), "u2": walk(0, 0, 0, 0, 0, 0, 1, 2, 3, 4, 3, 2, 1, 0)}
    ev = evaluate(m, paths, until=13)
    assert ev.states[9].holdings["u2"] == frozenset({"t1"})
    assert ev.metrics.targets["t1"].received == 13


def test_mission_length_is_the_first_step_the_base_has_all_pictures():
    m = line_mission(3, targets={"t1": 1, "t2": 3}, radio_range=1)
    metrics = evaluate(m, {"u1": walk(0, 1, 2, 3, 2, 1)}).metrics
    assert metrics.targets["t1"].received == 1
    assert metrics.targets["t2"].received == 5
    assert metrics.length == 5
    assert metrics.staleness == 0 + 2


def test_a_mission_that_misses_the_goal_by_the_horizon_fails():
    m = line_mission(4, targets={"t1": 4}, radio_range=1, horizon=6)
    metrics = evaluate(m, {"u1": walk(0, 1, 2, 3, 4, 3, 2, 1)}).metrics
    assert metrics.length is None
    assert not metrics.success
    assert metrics.staleness is None
    assert metrics.targets["t1"].taken == 4


def test_paths_shorter_than_the_horizon_are_extended_by_staying():
    m = line_mission(2, targets={"t1": 2}, radio_range=1)
    ev = evaluate(m, {"u1": walk(0, 1, 2)}, stop_at_goal=False)
    assert len(ev.states) == m.horizon + 1
    assert all(s.locations["u1"] == (2, 0) for s in ev.states[2:])
    assert location_at(walk(0, 1), 5) == (1, 0)


def test_a_uav_without_a_path_stays_at_its_start():
    m = line_mission(2, targets={"t1": 2}, uavs=("u1", "u2"), radio_range=1)
    ev = evaluate(m, {"u1": walk(0, 1, 2)}, stop_at_goal=False)
    assert {s.locations["u2"] for s in ev.states} == {(0, 0)}


def test_evaluation_stops_at_the_goal_unless_asked_to_go_on():
    m = line_mission(2, targets={"t1": 1}, radio_range=1)
    early = evaluate(m, {"u1": walk(0, 1)})
    full = evaluate(m, {"u1": walk(0, 1)}, stop_at_goal=False)
    assert len(early.states) == 2
    assert len(full.states) == m.horizon + 1
    assert early.metrics == full.metrics


def test_evaluation_runs_until_the_requested_step():
    m = line_mission(2, targets={"t1": 2}, radio_range=1, horizon=1)
    assert evaluate(m, {"u1": walk(0, 1, 2, 1)}).metrics.length is None
    ev = evaluate(m, {"u1": walk(0, 1, 2, 1)}, until=3)
    assert ev.until == 3 and len(ev.states) == 4
    assert ev.metrics.length == 3
    with pytest.raises(IndexError):
        ev.state(4)


def test_radio_range_compares_squared_distances_inclusively():
    m = tiny_mission(targets={"t1": (3, 4)}, uavs={"u1": (3, 4)}, radio_range=5)
    assert evaluate(m, {}).metrics.targets["t1"].received == 0
    m4 = tiny_mission(targets={"t1": (3, 4)}, uavs={"u1": (3, 4)}, radio_range=4)
    assert evaluate(m4, {}).metrics.targets["t1"].received is None


def test_several_targets_at_one_location_are_photographed_together():
    m = tiny_mission(targets={"t1": (3, 0), "t2": (3, 0)}, uavs={"u1": "hb"}, radio_range=3)
    metrics = evaluate(m, {"u1": [(0, 0), (3, 0)]}).metrics
    assert {t: (v.taken, v.received) for t, v in metrics.targets.items()} == {
        "t1": (1, 1),
        "t2": (1, 1),
    }


def test_contact_groups_partition_the_radio_nodes_in_a_stable_order():
    m = line_mission(6, targets={"t1": 6}, relays={"r1": 3, "r2": 6}, uavs=("u1", "u2"))
    groups = contact_groups(m, {"u1": (1, 0), "u2": (5, 0)})
    assert groups == (
        frozenset({"hb", "u1"}),
        frozenset({"r1"}),
        frozenset({"r2", "u2"}),
    )
    index = group_index(groups)
    assert set(index) == set(m.radio_nodes)


def test_evaluate_rejects_paths_of_unknown_uavs_and_empty_paths():
    m = line_mission(2, targets={"t1": 2})
    with pytest.raises(ValueError, match="ghost"):
        evaluate(m, {"ghost": walk(0)})
    with pytest.raises(ValueError, match="empty"):
        evaluate(m, {"u1": ()})
