"""The HTML replay page as text: self-contained, with the trace embedded, deterministic."""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser

from tests.render.conftest import paper_mission, paper_trace
from uavdsl.render.replay import embed_json, render_replay


class _Page(HTMLParser):
    """Collects tags, attributes and the text of script elements."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.tags: list[tuple[str, dict[str, str | None]]] = []
        self.scripts: list[tuple[dict[str, str | None], str]] = []
        self._in_script: dict[str, str | None] | None = None

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))
        if tag == "script":
            self._in_script = dict(attrs)
            self.scripts.append((self._in_script, ""))

    def handle_endtag(self, tag):
        if tag == "script":
            self._in_script = None

    def handle_data(self, data):
        if self._in_script is not None:
            attrs, text = self.scripts[-1]
            self.scripts[-1] = (attrs, text + data)


def page() -> tuple[str, _Page]:
    html = render_replay(paper_mission(), paper_trace())
    parser = _Page()
    parser.feed(html)
    parser.close()
    return html, parser


def test_the_replay_loads_nothing_from_outside():
    html, parsed = page()
    assert not re.search(r"https?:|//[a-z]", html, re.IGNORECASE)
    for tag, attrs in parsed.tags:
        assert "src" not in attrs, tag
        assert tag not in ("link", "img", "iframe", "object", "embed", "base")
        for name in ("href", "xlink:href"):
            assert attrs.get(name) is None or attrs[name].startswith("#"), (tag, attrs)
    assert "@import" not in html and "fetch(" not in html and "XMLHttpRequest" not in html
    assert all(u == "url(#plot-clip)" for u in re.findall(r"url\([^)]*\)", html))


def test_the_trace_is_embedded_as_json_in_a_script_element():
    _, parsed = page()
    data = [text for attrs, text in parsed.scripts if attrs.get("type") == "application/json"]
    (embedded,) = data
    value = json.loads(embedded)
    assert value["trace"] == paper_trace().to_dict()
    assert len(value["layout"]["frames"]) == len(paper_trace().steps)
    assert set(value["layout"]["nodes"]) == {"hb", *paper_mission().relays}


def test_the_page_has_controls_and_exposes_its_state():
    html, parsed = page()
    ids = {attrs.get("id") for _, attrs in parsed.tags}
    for needed in ("first", "prev", "play", "next", "last", "slider", "step-label", "errors"):
        assert needed in ids, needed
    assert ("svg", {"id": "map"}) in [(t, {"id": a.get("id")}) for t, a in parsed.tags]
    assert 'data-steps="11"' in html and '<ul id="errors"></ul>' in html


def test_embedded_json_cannot_close_its_script_element():
    text = embed_json({"note": "</script><script>alert(1)</script> & <!--"})
    assert "<" not in text and ">" not in text and "&" not in text
    assert json.loads(text)["note"].startswith("</script>")


def test_same_trace_gives_the_same_page():
    assert render_replay(paper_mission(), paper_trace()) == render_replay(
        paper_mission(), paper_trace()
    )
