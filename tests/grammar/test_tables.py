"""The shipped LALR tables: up to date with the grammar, equivalent to building it, safe to read."""

from __future__ import annotations

import io
import pickle
import subprocess
import sys
from pathlib import Path

import lark
import pytest

from uavdsl.grammar import tables
from uavdsl.grammar.build import AstBuilder
from uavdsl.grammar.lexer import MissionLexer
from uavdsl.grammar.syntax import _LinePostLexer, build_parser, mission_parser

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = Path(tables.__file__).with_name(tables.TABLES_FILE)


def _load(text: str, blob: bytes | None = None) -> lark.Lark | None:
    return tables.load_parser(text, MissionLexer, _LinePostLexer(), AstBuilder(), blob=blob)


def _shipped_lark_version() -> str:
    document = tables._LiteralUnpickler(io.BytesIO(SHIPPED.read_bytes())).load()
    return document["fingerprint"].split(":")[1]


def test_the_shipped_tables_are_the_grammar_s_or_the_parser_is_built() -> None:
    """Regenerate with ``python -m uavdsl.grammar.tables`` after editing ``mission.lark``."""
    if _shipped_lark_version() == lark.__version__:
        check = subprocess.run(
            [sys.executable, "-m", "uavdsl.grammar.tables", "--check"],
            capture_output=True,
            text=True,
            cwd=ROOT,
        )
        assert check.returncode == 0, check.stderr
        assert mission_parser().source_path == "<deserialized>"
    else:  # another Lark than the one that made the tables: they are not used
        assert _load(tables.grammar_text()) is None
        assert mission_parser().source_path != "<deserialized>"


@pytest.mark.parametrize("mission", sorted((ROOT / "missions").rglob("*.mission")), ids=str)
def test_the_loaded_parser_reads_every_bundled_mission_as_the_built_one(mission: Path) -> None:
    text = mission.read_text("utf-8")
    built = build_parser()
    loaded = _load(tables.grammar_text(), tables.dump_tables(built, tables.grammar_text()))
    assert loaded is not None
    built.options.transformer.path = loaded.options.transformer.path = "m"
    assert loaded.parse(text) == built.parse(text)


def test_tables_of_another_grammar_are_refused() -> None:
    assert _load(tables.grammar_text() + "\n// edited\n", SHIPPED.read_bytes()) is None


def test_damaged_tables_are_refused() -> None:
    assert _load(tables.grammar_text(), b"not a pickle") is None
    assert _load(tables.grammar_text(), SHIPPED.read_bytes()[:1000]) is None


class _Planted:
    """An object whose unpickling would create a file: the tables must never run it."""

    target = ""

    def __reduce__(self):  # type: ignore[no-untyped-def]
        return (Path.touch, (Path(self.target),))


def test_tables_that_name_a_class_or_function_never_run_it(tmp_path: Path) -> None:
    _Planted.target = str(tmp_path / "ran")
    text = tables.grammar_text()
    blob = pickle.dumps({"fingerprint": tables.fingerprint(text), "data": _Planted(), "memo": {}})
    assert _load(text, blob) is None
    assert not (tmp_path / "ran").exists()
    pickle.loads(blob)  # a plain unpickler does run it: the plant is real
    assert (tmp_path / "ran").exists()


def test_regenerating_gives_the_same_bytes_whatever_the_hash_seed(tmp_path: Path) -> None:
    blobs = set()
    for seed in ("1", "2"):
        out = subprocess.run(
            [
                sys.executable,
                "-c",
                "import sys; from uavdsl.grammar import tables;"
                " sys.stdout.buffer.write(tables._tables_bytes())",
            ],
            capture_output=True,
            cwd=ROOT,
            env={"PYTHONHASHSEED": seed, "PATH": "/usr/bin:/bin"},
            check=True,
        )
        blobs.add(out.stdout)
    assert len(blobs) == 1
