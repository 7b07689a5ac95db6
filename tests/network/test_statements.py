"""The network statements (docs/network.md): defaults, resolution, and no effect on the planner."""

from __future__ import annotations

from pathlib import Path

import pytest

from uavdsl.checks.files import load_checked
from uavdsl.compile.compiler import compile_mission
from uavdsl.model import Flow, NetworkSettings

MISSIONS = Path(__file__).resolve().parents[2] / "missions"

HEAD = """mission m
radio range 7
move range 3
base hb at (0, 0)
relay r1 at (0, 6)
target t1 at (3, 0)
uav u1 at hb
"""


def _mission(tmp_path: Path, text: str):
    path = tmp_path / "m.mission"
    path.write_text(text, encoding="utf-8")
    return load_checked(path)


def test_a_mission_without_network_statements_has_the_ideal_defaults(tmp_path: Path) -> None:
    net = _mission(tmp_path, HEAD).network
    assert net == NetworkSettings()
    assert net.bandwidth is None and net.loss_near == net.loss_far == 0.0
    assert net.picture_size == 1 and net.priority == "mission" and net.flows == ()
    assert not net.declared and net.ideal


def test_network_statements_resolve_to_settings(tmp_path: Path) -> None:
    net = _mission(
        tmp_path,
        HEAD
        + "network bandwidth 2\nnetwork loss 5% to 40.25%\npicture size 3\n"
        + "network priority fifo\ntraffic r1 -> hb rate 2\n"
        + "traffic u1 -> r1 rate 1 from step 3 to step 12\n",
    ).network
    assert net.declared and not net.ideal
    assert (net.bandwidth, net.loss_near, net.loss_far) == (2, 5.0, 40.25)
    assert (net.picture_size, net.priority) == (3, "fifo")
    assert net.flows == (Flow("r1", "hb", 2), Flow("u1", "r1", 1, 3, 12))


def test_a_lone_picture_size_declares_the_network_but_stays_ideal(tmp_path: Path) -> None:
    net = _mission(tmp_path, HEAD + "picture size 4\n").network
    assert net.declared and net.ideal


def test_flow_activity_is_inclusive() -> None:
    flow = Flow("r1", "hb", 1, 3, 5)
    assert [s for s in range(8) if flow.active(s)] == [3, 4, 5]
    assert Flow("r1", "hb", 1).active(10_000)


@pytest.mark.parametrize("strategy", ["aware", "optimistic", "unaware"])
def test_network_statements_do_not_change_the_compiled_program(
    tmp_path: Path, strategy: str
) -> None:
    plain = _mission(tmp_path, HEAD)
    loaded = _mission(
        tmp_path, HEAD + "network bandwidth 1\nnetwork loss 10% to 90%\ntraffic r1 -> hb rate 3\n"
    )
    assert compile_mission(loaded, strategy).facts == compile_mission(plain, strategy).facts
