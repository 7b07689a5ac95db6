"""Issue 14, defect 10: control characters in missions, and full or closed output streams.

Control characters in a description (``\\x01``, a form feed, ESC, U+FFFE)
validated cleanly and then made ill-formed SVG, a PNG ``ExpatError``
traceback and raw ESC in the replay; an include path with an OSC escape
sequence was echoed raw into E020. They are now refused where they are
written (``E007`` at the character), and whatever a message quotes from user
input is shown with its control characters escaped. A full or closed stdout
(``> /dev/full``, ``| head``) was an ``OSError`` traceback or "this is a bug
in uavdsl"; it is now one line on stderr and exit 2.
"""

from __future__ import annotations

import subprocess
import sys
import xml.dom.minidom
from pathlib import Path

import pytest

from tests.security.conftest import SMALL, run

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    ("char", "column"),
    [("\x01", 16), ("\x0c", 16), ("\x1b", 16), ("\ufffe", 16), ("\x85", 16), ("\u202e", 16)],
)
def test_a_control_character_in_the_description_is_e007(
    tmp_path: Path, char: str, column: int
) -> None:
    path = tmp_path / "m.mission"
    path.write_text(SMALL.replace("mission m\n", f'mission m "the {char}team"\n'), "utf-8")
    for command in ("validate", "plan", "render"):
        result = run(command, path, codes=(1, 2))
        output = result.stdout + result.stderr
        assert f"{path}:1:{column}: E007 " in output, output
        assert char not in output


def test_an_escape_sequence_in_an_include_path_is_e007_not_echoed(tmp_path: Path) -> None:
    path = tmp_path / "m.mission"
    path.write_text(SMALL + 'include "\x1b]0;owned\x07.mission"\n', "utf-8")
    result = run("validate", path, codes=(1,))
    assert f"{path}:8:10: E007 ESC (U+001B) is not allowed in mission text" in result.stdout
    assert "\x1b" not in result.stdout + result.stderr and "\x07" not in result.stdout


def test_a_file_name_from_the_command_line_is_shown_escaped(tmp_path: Path) -> None:
    name = tmp_path / "\x1b[2Jgone.mission"
    for args in (["validate", name], ["plan", name]):
        result = run(*args, codes=(2,))
        output = result.stdout + result.stderr
        assert "\x1b" not in output and "\\x1b[2Jgone.mission" in output, output


def test_the_svg_of_a_described_mission_is_well_formed(tmp_path: Path) -> None:
    path = tmp_path / "m.mission"
    path.write_text(SMALL.replace("mission m\n", 'mission m "a\ttab & <b>bold</b>"\n'), "utf-8")
    svg = run("render", path, codes=(0,)).stdout
    xml.dom.minidom.parseString(svg)  # raises on ill-formed XML


def _uavdsl(*args: str, **kwargs) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "uavdsl", *args],
        cwd=ROOT,
        text=True,
        timeout=120,
        **kwargs,
    )


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full (Linux)")
@pytest.mark.parametrize(
    "args",
    [
        ["plan", "missions/bridge.mission"],
        ["lint", "--format", "sarif", "missions/bridge.mission"],
        ["compile", "missions/bridge.mission"],
    ],
)
def test_a_full_stdout_is_one_line_and_exit_2(args: list[str]) -> None:
    with open("/dev/full", "w") as full:
        done = _uavdsl(*args, stdout=full, stderr=subprocess.PIPE)
    assert done.returncode == 2, done.stderr
    assert done.stderr == "uavdsl: error: cannot write the output: no space left on device\n"


BIG = """\
mission big
radio range 7
move range 3
horizon 30
base hb at (0, 0)
target t1 at (120, 120)
waypoints from (0, 0) to (120, 120) step 3
uav u1 at hb
"""
"""A mission whose compiled program (about 220 KB) is far larger than a pipe's buffer."""


def test_a_closed_pipe_is_one_line_and_exit_2(tmp_path: Path) -> None:
    mission = tmp_path / "big.mission"
    mission.write_text(BIG, encoding="utf-8")
    reader = subprocess.Popen(
        [sys.executable, "-m", "uavdsl", "compile", str(mission)],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert reader.stdout is not None
    reader.stdout.read(10)  # like `| head -c 10`: read a little, then go away
    reader.stdout.close()
    _, stderr = reader.communicate(timeout=120)
    assert reader.returncode == 2, stderr
    assert stderr == "uavdsl: error: cannot write the output: broken pipe\n"
