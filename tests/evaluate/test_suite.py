"""The suite: missions become self-contained texts, so workers need no shared file system."""

from __future__ import annotations

from pathlib import Path

from uavdsl.checks.files import load_checked
from uavdsl.evaluate.evaluation import load_suite
from uavdsl.evaluate.pipeline import check_text

MISSIONS = Path(__file__).resolve().parents[2] / "missions"


def test_includes_are_expanded_into_a_text_that_checks_to_the_same_mission() -> None:
    path = MISSIONS / "uav_lost.mission"
    [mission] = load_suite([path])
    assert "include" not in "".join(
        line for line in mission.text.splitlines() if not line.lstrip().startswith("#")
    )
    from_text = check_text(mission.text, mission.label)
    from_disk = load_checked(path)
    assert (from_text.radio_range, from_text.move_range, from_text.horizon) == (
        from_disk.radio_range,
        from_disk.move_range,
        from_disk.horizon,
    )
    assert from_text.position == from_disk.position and from_text.events == from_disk.events


def test_a_directory_gives_its_missions_in_sorted_order_and_skips_included_fragments() -> None:
    labels = [m.label for m in load_suite([MISSIONS])]
    assert labels == sorted(labels)
    assert not any("/common/" in label for label in labels)
