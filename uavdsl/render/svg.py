"""A tiny SVG writer: elements as text, attributes in the order given, numbers formatted one way.

Pictures are compared byte for byte (golden files, determinism tests), so
every number goes through :func:`num` (at most two decimals, no ``-0``, no
trailing zeros) and attributes keep the order the caller wrote them in. No
third-party library: the output is plain text that any SVG viewer reads.
"""

from __future__ import annotations

from collections.abc import Iterable
from xml.sax.saxutils import escape, quoteattr

__all__ = ["SVG_NS", "num", "points", "SvgWriter"]

SVG_NS = "http://www.w3.org/2000/svg"

AttrValue = str | int | float | None


def num(value: float) -> str:
    """A coordinate as text: rounded to 0.01, without trailing zeros or a negative zero."""
    text = f"{value:.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def points(pixels: Iterable[tuple[float, float]]) -> str:
    """The ``points`` attribute of a polyline or polygon."""
    return " ".join(f"{num(x)},{num(y)}" for x, y in pixels)


def _attrs(attrs: dict[str, AttrValue]) -> str:
    parts = []
    for key, value in attrs.items():
        if value is None:
            continue
        name = key.rstrip("_").replace("_", "-")
        if isinstance(value, bool):
            raise TypeError(f"attribute {name}: booleans are not SVG values")
        text = num(value) if isinstance(value, int | float) else value
        parts.append(f" {name}={quoteattr(text)}")
    return "".join(parts)


class SvgWriter:
    """Accumulates SVG elements; keywords ``class_`` and ``data_x`` become ``class``, ``data-x``.

    A ``None`` attribute is left out, so callers can pass optional attributes
    without branching.
    """

    def __init__(self) -> None:
        self._lines: list[str] = []
        self._depth = 0

    def open(self, tag: str, **attrs: AttrValue) -> None:
        self._lines.append(f"{'  ' * self._depth}<{tag}{_attrs(attrs)}>")
        self._depth += 1

    def close(self, tag: str) -> None:
        self._depth -= 1
        self._lines.append(f"{'  ' * self._depth}</{tag}>")

    def element(self, tag: str, text: str | None = None, **attrs: AttrValue) -> None:
        pad = "  " * self._depth
        if text is None:
            self._lines.append(f"{pad}<{tag}{_attrs(attrs)}/>")
        else:
            self._lines.append(f"{pad}<{tag}{_attrs(attrs)}>{escape(text)}</{tag}>")

    def comment(self, text: str) -> None:
        self._lines.append(f"{'  ' * self._depth}<!-- {text.replace('--', '- -')} -->")

    def extend(self, other: SvgWriter) -> None:
        """Append everything ``other`` wrote, indented to the current depth."""
        pad = "  " * self._depth
        self._lines.extend(pad + line for line in other._lines)

    def text(self) -> str:
        if self._depth:
            raise ValueError(f"{self._depth} element(s) left open")
        return "\n".join(self._lines) + "\n"
