"""Rasterizing the SVG map to PNG, with whichever backend this machine has.

The SVG is always written first and then rasterized, so the PNG shows exactly
the SVG. Two backends, tried in this order:

1. ``cairosvg`` (the ``png`` extra: ``pip install 'uavdsl[png]'``), which needs
   the system cairo library (Debian: ``libcairo2``). Deterministic bytes.
2. A headless ``chromium`` on ``PATH`` (Debian: ``apt-get install chromium``),
   taking a screenshot of the SVG at its own size.

When neither is available :func:`svg_to_png` raises
:class:`PngBackendUnavailable`, whose message says what to install.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

__all__ = [
    "PNG_BACKENDS",
    "PngBackendUnavailable",
    "available_png_backends",
    "svg_to_png",
    "chromium_command",
    "find_chromium",
]

PNG_BACKENDS: tuple[str, ...] = ("cairosvg", "chromium")
CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
CHROMIUM_TIMEOUT = 120.0

INSTALL_HINT = (
    "install the png extra and the cairo library (pip install 'uavdsl[png]'; "
    "Debian: apt-get install libcairo2), or chromium (apt-get install chromium), "
    "or write an .svg instead"
)


class PngBackendUnavailable(RuntimeError):
    """No backend can rasterize here; the message says which were tried and what to install."""


def _cairosvg():  # type: ignore[no-untyped-def]
    """The cairosvg module if it imports and finds the cairo library, else ``None``."""
    try:
        import cairosvg  # type: ignore[import-not-found,import-untyped]
    except (ImportError, OSError):
        # cairocffi raises OSError at import when the system cairo library is missing.
        return None
    return cairosvg


def find_chromium() -> str | None:
    """Path of a Chromium-family browser on ``PATH`` (``UAVDSL_CHROMIUM`` overrides)."""
    override = os.environ.get("UAVDSL_CHROMIUM")
    if override:
        return shutil.which(override)
    for name in CHROMIUM_NAMES:
        found = shutil.which(name)
        if found:
            return found
    return None


def chromium_command(browser: str, profile: str, *args: str) -> list[str]:
    """A headless chromium command line with the flags a closed-network machine needs."""
    return [
        browser,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--hide-scrollbars",
        f"--user-data-dir={profile}",
        *args,
    ]


def available_png_backends() -> tuple[str, ...]:
    """The backends that would work here, in the order :func:`svg_to_png` tries them."""
    found = []
    if _cairosvg() is not None:
        found.append("cairosvg")
    if find_chromium() is not None:
        found.append("chromium")
    return tuple(found)


def _svg_size(svg: str) -> tuple[int, int]:
    match = re.search(r'<svg[^>]*\swidth="(\d+)"[^>]*\sheight="(\d+)"', svg)
    if not match:
        raise ValueError("the SVG has no integer width and height")
    return int(match.group(1)), int(match.group(2))


def _with_chromium(browser: str, svg: str) -> bytes:
    width, height = _svg_size(svg)
    with tempfile.TemporaryDirectory(prefix="uavdsl-png-") as tmp:
        page = Path(tmp) / "map.svg"
        shot = Path(tmp) / "map.png"
        page.write_text(svg, encoding="utf-8")
        cmd = chromium_command(
            browser,
            str(Path(tmp) / "profile"),
            f"--window-size={width},{height}",
            "--default-background-color=ffffffff",
            f"--screenshot={shot}",
            page.as_uri(),
        )
        try:
            done = subprocess.run(cmd, capture_output=True, timeout=CHROMIUM_TIMEOUT, check=False)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise PngBackendUnavailable(f"chromium failed to run: {exc}") from None
        if not shot.exists():
            tail = done.stderr.decode("utf-8", "replace").strip().splitlines()[-1:]
            raise PngBackendUnavailable(
                f"chromium made no screenshot (exit {done.returncode}): {' '.join(tail)}"
            )
        return shot.read_bytes()


def svg_to_png(svg: str, *, backend: str = "auto") -> bytes:
    """Rasterize an SVG document (from :func:`uavdsl.render.render_map`) to PNG bytes.

    ``backend`` is ``"auto"`` (the first that works), ``"cairosvg"`` or
    ``"chromium"``. Raises :class:`PngBackendUnavailable` when it cannot.
    """
    if backend not in ("auto", *PNG_BACKENDS):
        raise ValueError(f"unknown PNG backend {backend!r}; choose from auto, cairosvg, chromium")
    if backend in ("auto", "cairosvg"):
        cairosvg = _cairosvg()
        if cairosvg is not None:
            return cairosvg.svg2png(bytestring=svg.encode("utf-8"))
        if backend == "cairosvg":
            raise PngBackendUnavailable(f"cairosvg or the cairo library is missing: {INSTALL_HINT}")
    browser = find_chromium()
    if browser is None:
        raise PngBackendUnavailable(f"no PNG backend (cairosvg, chromium) found: {INSTALL_HINT}")
    return _with_chromium(browser, svg)
