"""The parser's LALR tables, computed once and shipped with the package.

Building the LALR(1) parser from ``mission.lark`` takes 50-100 ms on the
development machine, and every command that reads a mission file paid it at
start-up. ``mission.tables`` holds the result of that analysis (Lark's own
serialized form: rules, terminals, parse table) so that a parser is loaded in
about 5 ms instead.

The file contains plain data only: Python literals written with :mod:`pickle`
and read back with an unpickler that refuses every class and function, so a
damaged or tampered file cannot run code; it can only fail to load. It carries
a fingerprint of the grammar text and of the Lark version that produced it.
When either differs (the grammar was edited, another Lark is installed), or the
file is missing or unreadable, :func:`load_parser` returns ``None`` and the
caller builds the parser from the grammar as before: the tables only ever save
time, they never change what is parsed.

Regenerate after editing the grammar (a test fails until you do)::

    python -m uavdsl.grammar.tables
"""

from __future__ import annotations

import hashlib
import io
import pickle
import pkgutil
from pathlib import Path
from typing import Any

import lark
from lark import Lark
from lark.grammar import Rule
from lark.lexer import Lexer, TerminalDef

__all__ = ["TABLES_FILE", "dump_tables", "fingerprint", "grammar_text", "load_parser"]

TABLES_FILE = "mission.tables"
"""The tables' file name, beside ``mission.lark`` in :mod:`uavdsl.grammar`."""

_FORMAT = 1
"""Bumped when the layout of the file changes."""

_CLASS_OPTIONS = ("lexer", "postlex", "transformer")
"""Lark options that hold objects, not data: given again at load time."""


def _package_file(name: str) -> bytes:
    """The bytes of a data file of :mod:`uavdsl.grammar`, as installed (directory or zip).

    Read through the package's loader (:func:`pkgutil.get_data`, which Lark
    imports anyway) rather than :mod:`importlib.resources`: importing that (and
    the :mod:`zipfile` it brings) cost every command 5-10 ms at start-up.
    """
    data = pkgutil.get_data("uavdsl.grammar", name)
    if data is None:  # pragma: no cover - a loader that cannot read data files
        raise FileNotFoundError(f"uavdsl.grammar has no readable {name}")
    return data


def grammar_text() -> str:
    """The text of ``mission.lark``, as installed (newlines read as text mode reads them)."""
    return io.TextIOWrapper(io.BytesIO(_package_file("mission.lark")), encoding="utf-8").read()


def fingerprint(text: str) -> str:
    """What the tables were computed from: the file format, the grammar and Lark's version."""
    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
    return f"{_FORMAT}:{lark.__version__}:{digest}"


def dump_tables(parser: Lark, text: str) -> bytes:
    """The tables of ``parser`` (built from ``text``) as the bytes of ``mission.tables``."""
    data, memo = parser.memo_serialize([TerminalDef, Rule])
    # memo_serialize shares the parser's own dicts: copy the ones edited here.
    data = dict(data, options=dict(data["options"]), parser=dict(data["parser"]))
    data["parser"]["lexer_conf"] = dict(data["parser"]["lexer_conf"], lexer_type=None)
    for option in _CLASS_OPTIONS:
        data["options"][option] = None
    data["parser"]["parser"] = _canonical_table(data["parser"]["parser"])
    document = {"fingerprint": fingerprint(text), "data": data, "memo": memo}
    return pickle.dumps(_unshared(document, {}), protocol=4)


def _unshared(value: Any, strings: dict[str, str]) -> Any:
    """``value`` rebuilt with no container shared and one object per distinct string.

    Pickle writes a shared object once and refers to it after, so equal data
    with different sharing gives different bytes; rebuilt so, equal data gives
    equal bytes.
    """
    if isinstance(value, dict):
        return {_unshared(k, strings): _unshared(v, strings) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return type(value)(_unshared(v, strings) for v in value)
    if isinstance(value, str):
        return strings.setdefault(value, value)
    return value


def _canonical_table(table: dict[str, Any]) -> dict[str, Any]:
    """The serialized LALR table with its tokens and states numbered canonically.

    Lark numbers both in the iteration order of sets of objects, which differs
    between processes; here tokens are numbered by name and states in the order
    a breadth-first walk from the start states meets them (tokens by name), so
    that the same grammar always gives the same bytes. Only numbers change.
    """
    names: dict[int, str] = table["tokens"]
    token_id = {old: new for new, old in enumerate(sorted(names, key=names.__getitem__))}
    states: dict[int, dict[int, tuple[int, Any]]] = table["states"]
    order: list[int] = []
    seen: set[int] = set()
    queue = [table["start_states"][start] for start in sorted(table["start_states"])]
    while queue:
        state = queue.pop(0)
        if state in seen:
            continue
        seen.add(state)
        order.append(state)
        for token in sorted(states[state], key=names.__getitem__):
            action, arg = states[state][token]
            if action == 0 and arg not in seen:  # a shift (or goto): arg is a state
                queue.append(arg)
    order += sorted(set(states) - seen)  # unreachable states (none in an LALR table)
    state_id = {old: new for new, old in enumerate(order)}

    def action(entry: tuple[int, Any]) -> tuple[int, Any]:
        kind, arg = entry
        return (kind, state_id[arg]) if kind == 0 else (kind, arg)

    return {
        "tokens": {
            token_id[old]: name for old, name in sorted(names.items(), key=lambda i: token_id[i[0]])
        },
        "states": {
            state_id[old]: {
                token_id[t]: action(a)
                for t, a in sorted(states[old].items(), key=lambda i: token_id[i[0]])
            }
            for old in order
        },
        "start_states": {k: state_id[v] for k, v in sorted(table["start_states"].items())},
        "end_states": {k: state_id[v] for k, v in sorted(table["end_states"].items())},
    }


class _LiteralUnpickler(pickle.Unpickler):
    """Reads Python literals only: any reference to a class or function is refused."""

    def find_class(self, module: str, name: str) -> Any:
        raise pickle.UnpicklingError(f"{TABLES_FILE} may hold plain data only, not {module}.{name}")


def load_parser(
    text: str, lexer: type[Lexer], postlex: Any, transformer: Any, blob: bytes | None = None
) -> Lark | None:
    """The parser of ``text`` from the shipped tables, or ``None`` when they do not match it.

    ``blob`` replaces the shipped file (for tests).
    """
    try:
        if blob is None:
            blob = _package_file(TABLES_FILE)
        document = _LiteralUnpickler(io.BytesIO(blob)).load()
        if not isinstance(document, dict) or document.get("fingerprint") != fingerprint(text):
            return None
        data, memo = document["data"], document["memo"]
        data["options"]["lexer"] = lexer
        data["parser"]["lexer_conf"]["lexer_type"] = lexer
        # Lark.load reads a pickle with any class allowed; this is its dict entry point.
        return Lark._load_from_dict(data, memo, postlex=postlex, transformer=transformer)
    except Exception:  # noqa: BLE001 - any failure means "build from the grammar instead"
        return None


def _tables_bytes() -> bytes:
    from uavdsl.grammar.syntax import build_parser

    return dump_tables(build_parser(), grammar_text())


def main(argv: list[str] | None = None) -> int:
    """Write ``mission.tables`` for the grammar of this source tree (``--check``: compare only).

    The bytes depend on the grammar and Lark's version only, not on the hash
    seed (:func:`_canonical_table`, :func:`_unshared`).
    """
    import sys

    args = sys.argv[1:] if argv is None else argv
    path = Path(__file__).with_name(TABLES_FILE)
    blob = _tables_bytes()
    if "--check" in args:
        if path.is_file() and path.read_bytes() == blob:
            print(f"{path} is up to date")
            return 0
        print(f"{path} is stale: run python -m uavdsl.grammar.tables", file=sys.stderr)
        return 1
    path.write_bytes(blob)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
