"""Reading the JSON and YAML documents that commands take besides missions: plans and traces.

A plan (``--plan``, ``check FILE PLAN``) and a trace (``render --trace``) come
from anywhere, often from a pull request, so they are read as untrusted
input, the same way by every command:

- :func:`read_text`: regular files only (a device, a FIFO, a socket, or a
  symbolic link to one is refused before anything is read; the file is opened
  without blocking, so a FIFO swapped in after the check cannot hang the
  command), at most ``limit + 1`` bytes are read, and the bytes must be UTF-8;
- :func:`parse_json` / :func:`parse_yaml`: nesting deeper than
  :data:`~uavdsl.limits.MAX_DOCUMENT_DEPTH` is refused while parsing, so
  ``[[[[...]]]]`` is a located diagnostic and never a ``RecursionError``;
  integers too long to convert, YAML aliases (which can make a small file
  expand into a huge value) and YAML tags other than the standard ones are
  refused too;
- :func:`json_lines`: the lines of a JSON Lines text, split on ``\\n`` only,
  so a U+2028 inside a string stays inside its line;
- the ``need_*`` helpers: the schema checks of a value (strict types: a bool
  is not an integer, ``1.9`` and ``" 1 "`` are not steps; integers within a
  documented range).

Problems are raised as :class:`DocumentError` (a message and a line and
column in the document); the plan and trace readers turn them into their
located ``E901``/``E903`` diagnostics.
"""

from __future__ import annotations

import os
import re
import stat
import sys
from collections.abc import Iterator, Mapping
from typing import Any

from uavdsl import limits

__all__ = [
    "DocumentError",
    "read_text",
    "read_bytes",
    "parse_json",
    "parse_yaml",
    "parse_document",
    "json_lines",
    "need",
    "need_int",
    "need_opt_int",
    "need_bool",
    "need_str",
    "need_list",
    "need_mapping",
    "need_point",
    "quoted",
]


class DocumentError(ValueError):
    """A document that cannot be used; ``line`` and ``column`` are 1-based, in characters."""

    def __init__(self, message: str, line: int = 1, column: int = 1) -> None:
        super().__init__(message)
        self.message = message
        self.line = line
        self.column = column


# -- bytes ---------------------------------------------------------------------------


def read_text(path: str | os.PathLike[str], limit: int, what: str = "the file") -> str:
    """The UTF-8 text of the regular file at ``path``, of at most ``limit`` bytes.

    ``what`` names the document in messages ("cannot read the plan: ...").
    """
    name = os.fspath(path)
    try:
        info = os.stat(name)  # follows symbolic links: a link to /dev/zero is a device
    except (OSError, ValueError) as exc:
        raise DocumentError(f"cannot read {what}: {_reason(exc)}") from None
    if stat.S_ISDIR(info.st_mode):
        raise DocumentError("is a directory, not a file")
    if not stat.S_ISREG(info.st_mode):
        raise DocumentError("is not a regular file (a device, a FIFO or a socket)")
    if info.st_size > limit:
        raise DocumentError(f"file too large ({info.st_size} bytes > {limit})")
    try:
        data = read_bytes(name, limit)
    except OSError as exc:
        raise DocumentError(f"cannot read {what}: {_reason(exc)}") from None
    if len(data) > limit:  # the file grew after the stat
        raise DocumentError(f"file too large (more than {limit} bytes)")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise DocumentError("not UTF-8 text", line, column) from None


def read_bytes(path: str, limit: int) -> bytes:
    """At most ``limit + 1`` bytes of ``path``, opened without blocking and only if regular.

    The caller has checked the file with ``os.stat``; this re-checks the opened
    file itself, so a FIFO or device swapped in since cannot hang or flood the
    reader. Raises :class:`DocumentError` for a file that is not regular any more,
    ``OSError`` when it cannot be read. The mission loader reads files this way too.
    """
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise DocumentError("is not a regular file (a device, a FIFO or a socket)")
        with os.fdopen(fd, "rb", closefd=False) as handle:
            return handle.read(limit + 1)
    finally:
        os.close(fd)


def _reason(exc: BaseException) -> str:
    if isinstance(exc, OSError):
        return (exc.strerror or str(exc)).lower()
    return str(exc)


# -- parsing -------------------------------------------------------------------------


def _too_deep() -> str:
    return f"nested more than {limits.MAX_DOCUMENT_DEPTH} levels deep"


def parse_json(text: str) -> Any:
    """One JSON value, nesting at most :data:`~uavdsl.limits.MAX_DOCUMENT_DEPTH` deep."""
    import json  # imported here: reading a mission file, the common case, needs no JSON

    if _may_be_too_deep(text):
        _locate_too_deep(text)
    try:
        return json.loads(text, parse_constant=_no_constant)
    except json.JSONDecodeError as exc:
        raise DocumentError(f"not valid JSON: {exc.msg}", exc.lineno, exc.colno) from None
    except RecursionError:  # the depth is bounded above; this is a second fence
        raise DocumentError(_too_deep()) from None
    except DocumentError:
        raise
    except ValueError as exc:  # an integer longer than Python converts
        raise DocumentError(_unusable("JSON", exc)) from None


def _unusable(language: str, exc: ValueError) -> str:
    if "integer string conversion" in str(exc):
        return f"an integer has more digits than can be read ({sys.get_int_max_str_digits()})"
    return f"not a usable {language} value: {exc}"


def _no_constant(name: str) -> Any:
    raise DocumentError(f"{name} is not a JSON number")


_STRING = re.compile(r'"[^"\\]*(?:\\.[^"\\]*)*"', re.DOTALL)
_NOT_BRACKET = re.compile(r"[^\[\]{}]+")
_INNERMOST = re.compile(r"[\[{][\]}]")
_STRUCTURAL = re.compile(r'\\.|["\[\]{}]', re.DOTALL)


def _may_be_too_deep(text: str) -> bool:
    """Whether the brackets outside strings may nest deeper than the limit (fast, linear).

    Strings and everything but brackets are dropped, then the innermost pairs
    are removed once per allowed level: brackets left over mean deeper nesting
    (or unbalanced brackets, which :func:`_locate_too_deep` tells apart).
    """
    deepest = limits.MAX_DOCUMENT_DEPTH
    if text.count("[") + text.count("{") <= deepest:
        return False
    brackets = _NOT_BRACKET.sub("", _STRING.sub("", text))
    for _ in range(deepest):
        brackets, removed = _INNERMOST.subn("", brackets)
        if not brackets or not removed:
            break
    return bool(brackets)


def _locate_too_deep(text: str) -> None:
    """Raise at the first bracket nested deeper than the limit, if there is one."""
    depth = 0
    in_string = False
    for match in _STRUCTURAL.finditer(text):
        token = match.group()
        if in_string:
            in_string = token != '"'
        elif token == '"':
            in_string = True
        elif token in "[{":
            depth += 1
            if depth > limits.MAX_DOCUMENT_DEPTH:
                pos = match.start()
                line = text.count("\n", 0, pos) + 1
                column = pos - (text.rfind("\n", 0, pos) + 1) + 1
                raise DocumentError(_too_deep(), line, column)
        elif token in "]}":
            depth -= 1


def parse_yaml(text: str) -> Any:
    """One YAML document with the safe loader, bounded in depth, without aliases.

    The event stream is checked first (the parser is iterative, so a deep
    document costs no recursion), then the document is built from the text.
    PyYAML is imported here, not with the module: the mission loader uses this
    module too, and ``uavdsl validate`` never reads YAML.
    """
    import yaml

    # libyaml's safe loader when PyYAML has it (several times faster), else PyYAML's own.
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    opening = (yaml.MappingStartEvent, yaml.SequenceStartEvent)
    closing = (yaml.MappingEndEvent, yaml.SequenceEndEvent)
    if len(text.encode("utf-8")) > limits.MAX_YAML_BYTES:
        raise DocumentError(
            f"a YAML document is at most {limits.MAX_YAML_BYTES} bytes (write JSON for more)"
        )
    try:
        depth = 0
        for event in yaml.parse(text, Loader=loader):
            if isinstance(event, opening):
                depth += 1
                if depth > limits.MAX_DOCUMENT_DEPTH:
                    raise _located(_too_deep(), event.start_mark)
            elif isinstance(event, closing):
                depth -= 1
            elif isinstance(event, yaml.AliasEvent):
                raise _located("YAML aliases (*name) are not allowed here", event.start_mark)
        return yaml.load(text, Loader=loader)  # noqa: S506 - a safe loader
    except DocumentError:
        raise
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line, column = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        problem = getattr(exc, "problem", None) or exc
        raise DocumentError(f"not valid YAML: {problem}", line, column) from None
    except RecursionError:
        raise DocumentError(_too_deep()) from None
    except ValueError as exc:  # an integer longer than Python converts
        raise DocumentError(_unusable("YAML", exc)) from None


def _located(message: str, mark: Any) -> DocumentError:
    return DocumentError(message, mark.line + 1, mark.column + 1)


def parse_document(text: str) -> Any:
    """JSON when the text starts with ``{`` or ``[``, YAML otherwise (a plan document)."""
    if text.lstrip().startswith(("{", "[")):
        return parse_json(text)
    return parse_yaml(text)


def json_lines(text: str) -> Iterator[tuple[int, str]]:
    """``(line number, line)`` of a JSON Lines text: split on ``\\n`` only, ``\\r\\n`` accepted.

    ``str.splitlines`` would also split at U+2028, U+0085 or a form feed,
    which JSON allows unescaped inside strings.
    """
    for number, line in enumerate(text.split("\n"), start=1):
        yield number, line.removesuffix("\r")


# -- schema --------------------------------------------------------------------------


def quoted(value: Any, width: int = 60) -> str:
    """A short, escaped rendering of a value for a message (never the whole of a huge value)."""
    if isinstance(value, list | dict) and len(value) > 4:
        kind = "list" if isinstance(value, list) else "mapping"
        return f"a {kind} of {len(value)} entries"
    text = repr(value)
    return text if len(text) <= width else text[: width - 3] + "..."


def need(obj: Mapping[str, Any], key: str, where: str) -> Any:
    """``obj[key]``, or a problem naming the missing key."""
    if key not in obj:
        raise DocumentError(f"{where}: missing field {key!r}")
    return obj[key]


def need_int(value: Any, where: str, low: int, high: int) -> int:
    """An integer (not a bool, a float or a string) in ``low..high``."""
    if type(value) is not int:
        raise DocumentError(f"{where} must be an integer, got {quoted(value)}")
    if not low <= value <= high:
        raise DocumentError(f"{where} must be in {low}..{high}, got {quoted(value)}")
    return value


def need_opt_int(value: Any, where: str, low: int, high: int) -> int | None:
    """``None`` (``null``), or an integer as :func:`need_int` wants it."""
    return None if value is None else need_int(value, where, low, high)


def need_bool(value: Any, where: str) -> bool:
    """``true`` or ``false``; the string ``"false"`` is not a bool."""
    if type(value) is not bool:
        raise DocumentError(f"{where} must be true or false, got {quoted(value)}")
    return value


def need_str(value: Any, where: str, max_length: int = limits.MAX_NAME_LENGTH) -> str:
    """A string of at most ``max_length`` characters."""
    if not isinstance(value, str):
        raise DocumentError(f"{where} must be a string, got {quoted(value)}")
    if len(value) > max_length:
        raise DocumentError(f"{where} is longer than {max_length} characters")
    return value


def need_list(value: Any, where: str, max_items: int) -> list[Any]:
    """A list (JSON array, YAML sequence) of at most ``max_items`` entries."""
    if not isinstance(value, list):
        raise DocumentError(f"{where} must be a list, got {quoted(value)}")
    if len(value) > max_items:
        raise DocumentError(f"{where} has {len(value)} entries; at most {max_items} are allowed")
    return value


def need_mapping(value: Any, where: str, max_items: int) -> Mapping[str, Any]:
    """A mapping with string keys, of at most ``max_items`` entries."""
    if not isinstance(value, Mapping):
        raise DocumentError(f"{where} must be a mapping, got {quoted(value)}")
    if len(value) > max_items:
        raise DocumentError(f"{where} has {len(value)} entries; at most {max_items} are allowed")
    for key in value:
        if not isinstance(key, str):
            raise DocumentError(f"{where}: keys must be strings, got {quoted(key)}")
    return value


def need_point(value: Any, where: str) -> tuple[int, int]:
    """A location ``[x, y]`` of integers within ``±MAX_ABS_COORDINATE``."""
    if not isinstance(value, list | tuple) or len(value) != 2:
        raise DocumentError(f"{where}: a location is [x, y], got {quoted(value)}")
    x, y = value
    if type(x) is not int or type(y) is not int:  # a bool is an int subclass: refuse it
        raise DocumentError(f"{where}: a location is [x, y] with integers, got {quoted(value)}")
    bound = limits.MAX_ABS_COORDINATE
    if abs(x) > bound or abs(y) > bound:
        raise DocumentError(f"{where}: coordinates are within ±{bound}, got {quoted(value)}")
    return (x, y)
