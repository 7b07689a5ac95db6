"""Standard output that fails with one line, not a traceback.

Kept free of heavy imports: :func:`uavdsl.cli.main` needs it before it
knows which command runs (``uavdsl --version`` must stay fast).
"""

from __future__ import annotations

__all__ = ["EXIT_CANNOT_RUN", "OutputClosed", "guarded"]

EXIT_CANNOT_RUN = 2
"""Exit code of every command that cannot run (bad mission file, unreadable input or output)."""


class OutputClosed(Exception):
    """Standard output cannot be written (a closed pipe, a full disk): not a bug in uavdsl.

    Deliberately not an ``OSError``, so that neither Click's quiet exit on a
    broken pipe nor a command's handling of its own file errors takes it for
    something else; :func:`uavdsl.cli.main` turns it into one line and exit 2.
    """

    def __init__(self, error: OSError) -> None:
        super().__init__((error.strerror or str(error)).lower())


class guarded:  # noqa: N801 - used like a function: sys.stdout = guarded(sys.stdout)
    """A stream whose write and flush raise :class:`OutputClosed` instead of ``OSError``."""

    def __init__(self, stream: object) -> None:
        self._stream = stream

    def write(self, data):  # type: ignore[no-untyped-def]
        try:
            return self._stream.write(data)  # type: ignore[attr-defined]
        except OSError as exc:
            raise OutputClosed(exc) from None

    def flush(self) -> None:
        try:
            self._stream.flush()  # type: ignore[attr-defined]
        except OSError as exc:
            raise OutputClosed(exc) from None

    @property
    def buffer(self) -> guarded:
        return guarded(self._stream.buffer)  # type: ignore[attr-defined]

    def __getattr__(self, name: str):  # type: ignore[no-untyped-def]
        return getattr(self._stream, name)
