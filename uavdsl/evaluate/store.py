"""The results store: every finished run's row, kept as soon as it finishes, keyed by its inputs.

A JSON Lines file, one ``{"key": ..., "row": {...}}`` line per finished run,
appended and flushed to disk run by run. An evaluation that stops (Ctrl-C, a
killed process, a machine that goes away) leaves every finished run in it; the
rerun reads it and computes only the runs whose key is missing. A line cut
short by a crash is ignored (that run is computed again). Runs whose worker
died are not kept: a rerun tries them again.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

__all__ = ["StoreError", "ResultsStore", "default_store_path"]

STORE_FORMAT = "uavdsl-runs/1"
RETRIED = frozenset({"worker-died"})
"""Statuses a rerun computes again (the run may succeed on a worker that stays up)."""


class StoreError(Exception):
    """The store file exists but is not a results store, or cannot be written."""


def default_store_path(results: Path) -> Path:
    """``results.csv`` -> ``results.runs.jsonl`` beside it (shared by every table format)."""
    return results.with_name(f"{results.stem}.runs.jsonl")


class ResultsStore:
    """The finished rows of an evaluation, on disk."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.rows: dict[str, dict[str, Any]] = {}
        self._file: Any = None
        if path.exists():
            self._read()

    def _read(self) -> None:
        try:
            lines = self.path.read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError) as exc:
            raise StoreError(f"{self.path}: cannot read the results store: {exc}") from None
        if lines and not lines[0].startswith(f'{{"format": "{STORE_FORMAT}"'):
            raise StoreError(
                f"{self.path}: not a uavdsl results store (its first line is not a "
                f"{STORE_FORMAT} header); move it away or choose another --store"
            )
        for line in lines[1:]:
            try:
                entry = json.loads(line)
                key, row = entry["key"], entry["row"]
            except (ValueError, KeyError, TypeError):
                continue  # a line cut short when the evaluation was killed
            if row.get("status") not in RETRIED:
                self.rows[key] = row

    def __contains__(self, key: str) -> bool:
        return key in self.rows

    def get(self, key: str) -> dict[str, Any] | None:
        return self.rows.get(key)

    def add(self, key: str, row: Mapping[str, Any]) -> None:
        """Keep ``row`` on disk now (flushed and synced), then in memory."""
        if row.get("status") in RETRIED:
            return
        try:
            if self._file is None:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                fresh = not self.path.exists() or self.path.stat().st_size == 0
                self._file = self.path.open("a", encoding="utf-8")
                if fresh:
                    self._file.write(json.dumps({"format": STORE_FORMAT}) + "\n")
                else:
                    self._file.write("\n")  # end a line cut short by an earlier crash
            self._file.write(json.dumps({"key": key, "row": dict(row)}, sort_keys=True) + "\n")
            self._file.flush()
            os.fsync(self._file.fileno())
        except OSError as exc:
            raise StoreError(f"{self.path}: cannot write the results store: {exc}") from None
        self.rows[key] = dict(row)

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None
