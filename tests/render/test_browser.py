"""The HTML replay in a real headless chromium: the DOM it builds, stepping, playing, no errors.

Chromium is driven with its own command line only (``--dump-dom`` after the
page's script has run, ``--virtual-time-budget`` to let timers fire,
``--screenshot``); the page reads its step, key presses and play state from
the URL fragment. No driver library. Without chromium the tests skip locally
and fail in CI (the ``CI`` environment variable is set there).
"""

from __future__ import annotations

import os
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest

from tests.render.conftest import paper_mission, paper_trace
from uavdsl.render.png import chromium_command, find_chromium
from uavdsl.render.replay import render_replay

TIMEOUT = 90


@pytest.fixture(scope="module")
def browser() -> str:
    found = find_chromium()
    if found is None:
        reason = "chromium is not installed (Debian: apt-get install -y chromium)"
        if os.environ.get("CI"):
            pytest.fail(f"{reason}; CI must install it")
        pytest.skip(reason)
    return found


@pytest.fixture(scope="module")
def replay(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("replay") / "replay.html"
    path.write_text(render_replay(paper_mission(), paper_trace()), encoding="utf-8")
    return path


class _Dom(HTMLParser):
    """Elements of the dumped DOM: (tag, attributes, text directly inside)."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.elements: list[tuple[str, dict[str, str], list[str]]] = []
        self._open: list[int] = []

    def handle_starttag(self, tag, attrs):
        self.elements.append((tag, {k: v or "" for k, v in attrs}, []))
        if tag not in ("meta", "input", "br", "hr", "img", "link", "path", "line", "circle"):
            self._open.append(len(self.elements) - 1)

    def handle_startendtag(self, tag, attrs):
        self.elements.append((tag, {k: v or "" for k, v in attrs}, []))

    def handle_endtag(self, tag):
        while self._open:
            i = self._open.pop()
            if self.elements[i][0] == tag:
                break

    def handle_data(self, data):
        for i in self._open:
            self.elements[i][2].append(data)

    def find(self, **attrs: str) -> list[tuple[str, dict[str, str], str]]:
        out = []
        for tag, a, text in self.elements:
            if all(a.get(k.replace("_", "-")) == v for k, v in attrs.items()):
                out.append((tag, a, "".join(text)))
        return out

    def one(self, **attrs: str) -> tuple[str, dict[str, str], str]:
        (found,) = self.find(**attrs)
        return found


def run(browser: str, profile: Path, *args: str) -> subprocess.CompletedProcess[str]:
    cmd = chromium_command(browser, str(profile), "--enable-logging=stderr", "--v=0", *args)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT, check=False)


def load(browser: str, page: Path, fragment: str, tmp_path: Path, *flags: str) -> _Dom:
    done = run(browser, tmp_path / "profile", *flags, "--dump-dom", f"{page.as_uri()}#{fragment}")
    assert done.returncode == 0, done.stderr[-2000:]
    console = [line for line in done.stderr.splitlines() if ":CONSOLE" in line]
    assert console == [], console  # the page logs nothing, so any console line is an error
    dom = _Dom()
    dom.feed(done.stdout)
    body = dom.one(data_ready="true")
    assert body[0] == "body", "the replay script did not finish"
    (_, errors, text) = dom.one(id="errors")
    assert text.strip() == "", f"errors in the page: {text}"
    return dom


def uav_positions(dom: _Dom) -> dict[str, tuple[int, int]]:
    return {
        a["data-uav"]: (int(a["data-x"]), int(a["data-y"]))
        for tag, a, _ in dom.elements
        if tag == "g" and a.get("class") == "uav"
    }


def expected_positions(step: int) -> dict[str, tuple[int, int]]:
    record = paper_trace().step(step)
    return {u: tuple(e["at"]) for u, e in record["uavs"].items()}


def test_the_page_opens_at_the_step_of_the_fragment(browser, replay, tmp_path):
    dom = load(browser, replay, "step=7", tmp_path)
    assert dom.one(id="step-label")[2] == "step 7"
    assert dom.find(data_step="7")[0][0] == "body"
    assert uav_positions(dom) == expected_positions(7)
    assert dom.one(id="slider")[1]["max"] == "10"


def test_stepping_with_the_arrow_keys_moves_the_uavs(browser, replay, tmp_path):
    before = load(browser, replay, "step=2", tmp_path)
    after = load(
        browser, replay, "step=2&keys=ArrowRight,ArrowRight,ArrowRight,ArrowLeft", tmp_path
    )
    assert after.one(id="step-label")[2] == "step 4"
    assert uav_positions(before) == expected_positions(2)
    assert uav_positions(after) == expected_positions(4)
    assert uav_positions(after) != uav_positions(before)


def test_home_and_end_keys_go_to_the_first_and_last_step(browser, replay, tmp_path):
    assert load(browser, replay, "step=5&keys=End", tmp_path).one(id="step-label")[2] == "step 10"
    assert load(browser, replay, "step=5&keys=Home", tmp_path).one(id="step-label")[2] == "step 0"


def test_playing_advances_the_step_as_time_passes(browser, replay, tmp_path):
    dom = load(browser, replay, "play=1", tmp_path, "--virtual-time-budget=2500")
    (_, body, _) = dom.find(data_ready="true")[0]
    assert int(body["data-step"]) >= 2
    assert uav_positions(dom) == expected_positions(int(body["data-step"]))


def test_failed_relays_are_greyed_and_crossed_from_the_step_they_fail(browser, replay, tmp_path):
    def down_relays(dom: _Dom) -> set[str]:
        return {
            a["data-node"]
            for tag, a, _ in dom.elements
            if tag == "polygon" and a.get("class") == "relay down"
        }

    assert down_relays(load(browser, replay, "step=5", tmp_path)) == set()
    dom = load(browser, replay, "step=6", tmp_path)
    assert down_relays(dom) == {"r5", "r6", "r7"}
    assert len(dom.find(**{"class": "down-cross"})) == 3
    links = {a["data-link"] for _, a, _ in dom.find(**{"class": "link"})}
    assert links and not any("r5" in link or "r6" in link for link in links)


def test_the_log_shows_what_the_agents_did_up_to_the_step(browser, replay, tmp_path):
    dom = load(browser, replay, "step=6", tmp_path)
    now = [(a["data-who"], a["data-kind"]) for tag, a, _ in dom.elements if a.get("class") == "now"]
    assert ("u2", "explanation") in now and ("world", "event") in now
    future = [a for tag, a, _ in dom.elements if a.get("class") == "future"]
    assert future and all(int(a["data-step"]) > 6 for a in future)
    # u1's surprise at step 8 is not shown yet
    assert ("u1", "unexpected") in [(a["data-who"], a["data-kind"]) for a in future]
    (_, _, text) = dom.one(id="step-events")
    assert "u2 explains it by break(r5)" in text and "u2 replans: " in text


def test_the_panel_shows_pictures_held_and_what_the_base_has(browser, replay, tmp_path):
    dom = load(browser, replay, "step=9", tmp_path)
    base = dom.one(id="base-pictures")
    expected = paper_trace().step(9)["base_pictures"]
    assert base[1]["data-count"] == str(len(expected))
    holding = {a["data-node"]: text for _, a, text in dom.find(**{"class": "holding"})}
    assert holding["u1"] == " ".join(paper_trace().step(9)["holders"]["u1"])


def test_a_screenshot_of_the_replay_is_a_png(browser, replay, tmp_path):
    shot = tmp_path / "replay.png"
    done = run(
        browser,
        tmp_path / "profile",
        "--window-size=1400,1000",
        f"--screenshot={shot}",
        f"{replay.as_uri()}#step=7",
    )
    assert done.returncode == 0, done.stderr[-2000:]
    data = shot.read_bytes()
    assert data.startswith(b"\x89PNG\r\n\x1a\n") and len(data) > 20_000
