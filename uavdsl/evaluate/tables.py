"""Results tables on disk: CSV, JSON Lines or Parquet, chosen by the file's extension.

Writing is deterministic (the same rows give the same bytes; Parquet without
creation metadata that changes) and atomic (a temporary file renamed into
place, so an interrupted write never leaves half a table). Reading gives back
the rows with their types (``None`` for empty cells).
"""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from uavdsl.evaluate.runs import FIELDS

__all__ = ["TABLE_FORMATS", "TableError", "table_format", "write_rows", "read_rows"]

TABLE_FORMATS = {".csv": "csv", ".jsonl": "jsonl", ".parquet": "parquet"}

_INTS = {
    "seed",
    "predicted_length",
    "predicted_staleness",
    "length",
    "staleness",
    "explanations",
    "replans",
    "timeouts",
    "budget_hits",
    "scripted_events",
}
_BOOLS = {"replan", "optimal", "success", "reproducible"}
_FLOATS = {"solve_seconds", "simulation_seconds"}


class TableError(Exception):
    """A results file of an unknown format, unreadable, or not a results table."""


def table_format(path: Path) -> str:
    """``csv``, ``jsonl`` or ``parquet`` from the extension, or :class:`TableError`."""
    fmt = TABLE_FORMATS.get(path.suffix.lower())
    if fmt is None:
        raise TableError(
            f"{path}: unknown results format {path.suffix or '(no extension)'!r}; "
            "use .csv, .jsonl or .parquet"
        )
    if fmt == "parquet":
        _pyarrow(path)
    return fmt


def _pyarrow(path: Path) -> Any:
    try:
        import pyarrow
        import pyarrow.parquet  # noqa: F401
    except ImportError:
        raise TableError(
            f"{path}: Parquet needs pyarrow: pip install 'uavdsl[eval]', or use .csv or .jsonl"
        ) from None
    return pyarrow


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def _csv_bytes(rows: Sequence[Mapping[str, Any]], fields: Sequence[str]) -> bytes:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(fields)
    for row in rows:
        writer.writerow([_cell(row.get(f)) for f in fields])
    return buf.getvalue().encode("utf-8")


def _jsonl_bytes(rows: Sequence[Mapping[str, Any]], fields: Sequence[str]) -> bytes:
    lines = [json.dumps({f: row.get(f) for f in fields}) for row in rows]
    return "".join(line + "\n" for line in lines).encode("utf-8")


def _arrow_type(pa: Any, field: str) -> Any:
    if field in _INTS:
        return pa.int64()
    if field in _BOOLS:
        return pa.bool_()
    if field in _FLOATS:
        return pa.float64()
    return pa.string()


def _parquet_bytes(path: Path, rows: Sequence[Mapping[str, Any]], fields: Sequence[str]) -> bytes:
    pa = _pyarrow(path)
    import pyarrow.parquet as pq

    schema = pa.schema([(f, _arrow_type(pa, f)) for f in fields])
    table = pa.table({f: [row.get(f) for row in rows] for f in fields}, schema=schema)
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink, compression="zstd", store_schema=False)
    return sink.getvalue().to_pybytes()


def write_rows(path: Path, rows: Iterable[Mapping[str, Any]], *, timing: bool = True) -> None:
    """Write ``rows`` to ``path`` in the format of its extension (atomically)."""
    fmt = table_format(path)
    fields = [f for f in FIELDS if timing or f not in ("solve_seconds", "simulation_seconds")]
    rows = list(rows)
    if fmt == "csv":
        data = _csv_bytes(rows, fields)
    elif fmt == "jsonl":
        data = _jsonl_bytes(rows, fields)
    else:
        data = _parquet_bytes(path, rows, fields)
    directory = path.parent if str(path.parent) else Path(".")
    try:
        directory.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=directory)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would hide the results from others
            os.replace(tmp, path)
        except BaseException:
            os.unlink(tmp)
            raise
    except OSError as exc:
        raise TableError(f"{path}: cannot write the results: {exc}") from None


def _typed(field: str, value: Any) -> Any:
    if value is None or value == "":
        return None
    if field in _INTS:
        return int(value)
    if field in _BOOLS:
        if isinstance(value, bool):
            return value
        if value not in ("true", "false"):
            raise ValueError(f"{field} must be true or false, not {value!r}")
        return value == "true"
    if field in _FLOATS:
        return float(value)
    return str(value)


REQUIRED = ("mission", "strategy", "seed", "replan", "status", "length", "staleness", "success")


def read_rows(path: Path) -> list[dict[str, Any]]:
    """The rows of a results table written by :func:`write_rows` (any of the three formats)."""
    fmt = table_format(path)
    try:
        if fmt == "parquet":
            import pyarrow.parquet as pq

            raw = pq.read_table(path).to_pylist()
        else:
            text = path.read_text(encoding="utf-8")
            if fmt == "csv":
                raw = list(csv.DictReader(io.StringIO(text)))
            else:
                raw = [json.loads(line) for line in text.splitlines() if line.strip()]
    except (OSError, UnicodeDecodeError) as exc:
        raise TableError(f"{path}: cannot read the results: {exc}") from None
    except Exception as exc:  # malformed JSON, a file that is not Parquet, ...
        raise TableError(f"{path}: not a {fmt} results table: {exc}") from None
    if raw and not all(isinstance(r, dict) for r in raw):
        raise TableError(f"{path}: not a results table (lines are not JSON objects)")
    missing = [f for f in REQUIRED if raw and f not in raw[0]]
    if missing:
        raise TableError(
            f"{path}: not a uavdsl results table (no column {', '.join(missing)}); "
            "it is written by `uavdsl evaluate`"
        )
    try:
        return [{f: _typed(f, r[f]) for f in FIELDS if f in r} for r in raw]
    except (ValueError, TypeError) as exc:
        raise TableError(f"{path}: bad value in the results: {exc}") from None
