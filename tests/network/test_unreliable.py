"""The unreliable network (docs/network.md): capacity, loss, multi-hop, flows, priority, seeds."""

from __future__ import annotations

import math

import pytest

from tests.network.helpers import CHAIN, mission
from uavdsl.runtime.network import IdealNetwork, UnreliableNetwork, network_for
from uavdsl.runtime.radio.channel import loss_probability
from uavdsl.runtime.radio.queues import Fifo, MissionPriority
from uavdsl.world.pictures import no_pictures

UP = frozenset({"hb", "r1", "r2", "u1"})


def _run(m, steps: int, seed: int = 0, where=None):
    """Steps of the network alone: u1 stays at t1 holding its picture from step 0."""
    net = UnreliableNetwork(m, seed)
    holdings = dict(no_pictures(m))
    holdings["u1"] = frozenset({"t1"})
    where = where or {"u1": m.position["u1"]}
    out = []
    for s in range(steps):
        ex = net.exchange(s, where, UP, holdings)
        holdings = dict(ex.holdings)
        out.append(ex)
    return net, out


def _base_gets(exchanges, target: str = "t1") -> int | None:
    return next((i for i, ex in enumerate(exchanges) if target in ex.holdings["hb"]), None)


def test_unlimited_lossless_crosses_every_hop_in_one_step() -> None:
    _, out = _run(mission(CHAIN + "picture size 5\n"), 1)
    assert out[0].holdings["hb"] == frozenset({"t1"})
    assert out[0].trace is not None and out[0].trace.pictures.delivered == 5


def test_bandwidth_one_still_moves_a_message_over_several_hops_in_a_step() -> None:
    _, out = _run(mission(CHAIN + "network bandwidth 1\n"), 1)
    assert _base_gets(out) == 0


@pytest.mark.parametrize(("size", "bandwidth"), [(3, 1), (5, 2), (4, 4), (7, 3)])
def test_a_picture_of_size_k_needs_ceil_k_over_b_steps(size: int, bandwidth: int) -> None:
    m = mission(CHAIN + f"picture size {size}\nnetwork bandwidth {bandwidth}\n")
    _, out = _run(m, size + 2)
    assert _base_gets(out) == math.ceil(size / bandwidth) - 1


def test_a_node_holds_a_picture_only_with_all_its_messages() -> None:
    _, out = _run(mission(CHAIN + "picture size 3\nnetwork bandwidth 2\n"), 2)
    assert "t1" not in out[0].holdings["hb"]
    assert out[0].trace.queues["u1"] >= 1
    assert "t1" in out[1].holdings["hb"]


def test_total_loss_delivers_nothing_but_uses_the_capacity() -> None:
    net, out = _run(mission(CHAIN + "network loss 100% to 100%\nnetwork bandwidth 2\n"), 5)
    assert _base_gets(out) is None
    pictures = net.summary().pictures
    assert pictures.delivered == 0 and pictures.sent == pictures.lost == 5


def test_loss_is_linear_in_the_link_length() -> None:
    net = mission(CHAIN + "network loss 10% to 50%\n").network
    assert loss_probability(net, 0, 8) == pytest.approx(0.10)
    assert loss_probability(net, 4, 8) == pytest.approx(0.30)
    assert loss_probability(net, 8, 8) == pytest.approx(0.50)


def test_lost_messages_are_sent_again_later_and_arrive() -> None:
    net, out = _run(mission(CHAIN + "network loss 50% to 50%\npicture size 4\n"), 30, seed=3)
    got = _base_gets(out)
    assert got is not None and got > 0
    counters = net.summary().pictures
    assert counters.lost > 0 and counters.sent > counters.delivered


def test_the_same_seed_gives_the_same_run_and_another_seed_another() -> None:
    m = mission(CHAIN + "network loss 30% to 60%\npicture size 6\nnetwork bandwidth 2\n")
    runs = [[ex.trace for ex in _run(m, 12, seed=s)[1]] for s in (1, 1, 2)]
    assert runs[0] == runs[1]
    assert runs[0] != runs[2]


def test_a_flow_travels_a_shortest_path_and_is_delivered() -> None:
    net, out = _run(mission(CHAIN + "traffic r2 -> hb rate 2\n"), 3)
    bg = net.summary().background
    assert (bg.offered, bg.delivered, bg.dropped) == (6, 6, 0)
    loads = {(x.sender, x.receiver) for x in out[0].trace.loads if x.sent}
    assert {("r2", "r1"), ("r1", "hb")} <= loads


def test_a_flow_whose_ends_are_not_in_contact_is_dropped_for_the_step() -> None:
    # r2 is down: u1 (at t1) cannot reach the base while the flow is active.
    m = mission(CHAIN + "traffic u1 -> hb rate 2 from step 1 to step 2\n")
    net = UnreliableNetwork(m)
    holdings = dict(no_pictures(m))
    for s in range(4):
        holdings = dict(
            net.exchange(s, {"u1": (15, 0)}, frozenset({"hb", "r1", "u1"}), holdings).holdings
        )
    bg = net.summary().background
    assert (bg.offered, bg.dropped, bg.delivered) == (0, 4, 0)


@pytest.mark.parametrize("rate", [2, 3])
def test_fifo_makes_a_picture_wait_behind_older_background(rate: int) -> None:
    # r2 forwards background at one message per step; the flow offers `rate`.
    # The mission priority lets the picture overtake what r2 queued at step 0
    # (it arrives at step 1: r1 -> hb was already used by background at step 0);
    # fifo sends it after step 0's `rate` background messages.
    text = CHAIN + f"network bandwidth 1\ntraffic r2 -> hb rate {rate}\n"
    _, mission_first = _run(mission(text), 8)
    _, fifo = _run(mission(text + "network priority fifo\n"), 8)
    assert _base_gets(mission_first) == 1
    assert _base_gets(fifo) == rate


def test_disciplines_order_entries_as_documented() -> None:
    from uavdsl.runtime.radio.queues import BackgroundBatch, PictureEntry

    old_bg = BackgroundBatch(0, "hb", (0, 1), 1, 0)
    fresh = PictureEntry("t2", 1, (3, 0), 3, False)
    older = PictureEntry("t1", 0, (1, 0), 1, False)
    delivered = PictureEntry("t3", 2, (0, 0), 0, True)
    entries = [old_bg, fresh, older, delivered]
    assert sorted(entries, key=MissionPriority().key) == [older, fresh, delivered, old_bg]
    assert sorted(entries, key=Fifo().key) == [delivered, old_bg, older, fresh]


def test_queues_report_waiting_background() -> None:
    net, out = _run(mission(CHAIN + "network bandwidth 1\ntraffic r2 -> hb rate 3\n"), 4)
    assert out[-1].trace.queues["r2"] > out[0].trace.queues["r2"]
    assert net.summary().max_queue >= out[-1].trace.queues["r2"]


def test_network_statements_choose_the_unreliable_network() -> None:
    plain, lossy = mission(CHAIN), mission(CHAIN + "picture size 2\n")
    assert isinstance(network_for(plain), IdealNetwork)
    assert isinstance(network_for(lossy), UnreliableNetwork)
    assert isinstance(network_for(lossy, kind="ideal"), IdealNetwork)
    assert isinstance(network_for(plain, kind="unreliable"), UnreliableNetwork)
    with pytest.raises(ValueError):
        network_for(plain, kind="perfect")
