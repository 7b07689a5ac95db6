"""PNG output: the SVG rasterized by whichever backend is here, or a clear located error."""

from __future__ import annotations

import os

import pytest

from tests.render.conftest import small_mission
from uavdsl.render import png
from uavdsl.render.mapview import render_map

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _need(backend: str) -> None:
    """CI installs chromium (the browser tests need it); cairosvg is an optional extra."""
    if backend not in png.available_png_backends():
        if backend == "chromium" and os.environ.get("CI"):
            pytest.fail("chromium is missing in CI (apt-get install -y chromium)")
        pytest.skip(f"PNG backend {backend} is not installed here")


def test_cairosvg_rasterizes_the_map_deterministically():
    _need("cairosvg")
    svg = render_map(small_mission())
    first = png.svg_to_png(svg, backend="cairosvg")
    assert first.startswith(PNG_MAGIC) and first == png.svg_to_png(svg, backend="cairosvg")


def test_chromium_rasterizes_the_map_at_its_size():
    _need("chromium")
    svg = render_map(small_mission())
    data = png.svg_to_png(svg, backend="chromium")
    assert data.startswith(PNG_MAGIC)
    width = int.from_bytes(data[16:20], "big")
    assert f'width="{width}"' in svg


def test_without_any_backend_the_error_says_what_to_install(monkeypatch):
    monkeypatch.setattr(png, "_cairosvg", lambda: None)
    monkeypatch.setattr(png, "find_chromium", lambda: None)
    assert png.available_png_backends() == ()
    with pytest.raises(png.PngBackendUnavailable, match="uavdsl\\[png\\].*chromium"):
        png.svg_to_png(render_map(small_mission()))


def test_an_unknown_backend_is_refused():
    with pytest.raises(ValueError, match="unknown PNG backend"):
        png.svg_to_png("<svg/>", backend="paint")
