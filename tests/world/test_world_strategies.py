"""docs/world-model.md: the three network models a planner may assume."""

from __future__ import annotations

import pytest

from tests.support.missions import line_mission
from uavdsl.world.contact import (
    NETWORK_MODELS,
    AwareNetwork,
    OptimisticNetwork,
    UnawareNetwork,
    contact_groups,
    network_model,
)
from uavdsl.world.metrics import evaluate


def walk(*xs: int) -> tuple[tuple[int, int], ...]:
    return tuple((x, 0) for x in xs)


def test_the_strategy_names_are_the_documented_three():
    assert NETWORK_MODELS == ("aware", "optimistic", "unaware")
    m = line_mission(2, targets={"t1": 2})
    assert isinstance(network_model(m, "aware"), AwareNetwork)
    assert isinstance(network_model(m, "optimistic"), OptimisticNetwork)
    assert isinstance(network_model(m, "unaware"), UnawareNetwork)
    with pytest.raises(ValueError, match="unknown network model 'telepathic'"):
        network_model(m, "telepathic")


def test_optimistic_puts_every_radio_node_in_contact_with_every_other():
    m = line_mission(6, targets={"t1": 6}, relays={"r1": 3}, uavs=("u1", "u2"), radio_range=1)
    groups = contact_groups(m, {"u1": (6, 0), "u2": (3, 0)}, model="optimistic")
    assert groups == (frozenset(m.radio_nodes),)
    metrics = evaluate(m, {"u1": walk(0, 1, 2, 3, 4, 5, 6)}, "optimistic").metrics
    assert (metrics.targets["t1"].taken, metrics.targets["t1"].received) == (6, 6)


def test_optimistic_still_leaves_down_nodes_alone():
    m = line_mission(6, targets={"t1": 6}, relays={"r1": 3}, radio_range=1)
    groups = contact_groups(m, {"u1": (6, 0)}, up=frozenset({"hb", "r1"}), model="optimistic")
    assert groups == (frozenset({"hb", "r1"}), frozenset({"u1"}))


def test_unaware_delivers_only_at_the_base_location():
    m = line_mission(3, targets={"t1": 2}, radio_range=3)
    # In the real world the picture arrives at once; in the unaware model only at home.
    assert evaluate(m, {"u1": walk(0, 1, 2, 1, 0)}, "aware").metrics.targets["t1"].received == 2
    unaware = evaluate(m, {"u1": walk(0, 1, 2, 1, 0)}, "unaware").metrics
    assert unaware.targets["t1"].received == 4
    assert unaware.staleness == 2


def test_unaware_ignores_relays():
    m = line_mission(4, targets={"t1": 4}, relays={"r1": 2}, radio_range=2)
    groups = contact_groups(m, {"u1": (4, 0)}, model="unaware")
    assert groups == (frozenset({"hb"}), frozenset({"r1"}), frozenset({"u1"}))


def test_unaware_uavs_do_not_share_away_from_the_base():
    m = line_mission(3, targets={"t1": 3}, uavs=("u1", "u2"), radio_range=3)
    groups = contact_groups(m, {"u1": (3, 0), "u2": (3, 0)}, model="unaware")
    assert frozenset({"u1"}) in groups and frozenset({"u2"}) in groups
    # u2 meets u1 at x=2 after u1 photographed t1, flies home, and brings nothing.
    paths = {"u1": walk(0, 1, 2, 3, 2), "u2": walk(0, 1, 1, 1, 2, 1, 0)}
    metrics = evaluate(m, paths, "unaware").metrics
    assert metrics.targets["t1"].received is None


def test_unaware_uavs_at_the_base_are_in_contact_with_it_and_so_with_each_other():
    m = line_mission(3, targets={"t1": 3}, uavs=("u1", "u2"), radio_range=3)
    groups = contact_groups(m, {"u1": (0, 0), "u2": (0, 0)}, model="unaware")
    assert groups[0] == frozenset({"hb", "u1", "u2"})


def test_unaware_base_that_is_down_receives_nothing():
    m = line_mission(3, targets={"t1": 0}, radio_range=3)
    groups = contact_groups(m, {"u1": (0, 0)}, up=frozenset({"u1"}), model="unaware")
    assert groups == (frozenset({"hb"}), frozenset({"u1"}))


def test_the_same_paths_score_best_with_optimistic_and_worst_with_unaware():
    m = line_mission(4, targets={"t1": 4}, relays={"r1": 2}, radio_range=2, horizon=10)
    paths = {"u1": walk(0, 1, 2, 3, 4, 3, 2, 1, 0)}
    lengths = {name: evaluate(m, paths, name).metrics.length for name in NETWORK_MODELS}
    assert lengths == {"optimistic": 4, "aware": 4, "unaware": 8}
    assert evaluate(m, paths, "aware").model == "aware"
