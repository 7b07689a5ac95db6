"""Load a mission from disk: read it safely, parse it, and expand its includes in place.

:func:`load` never raises for a problem the user caused (a missing file, a
directory, a permission, bad bytes, a syntax error, an include cycle): it
returns a :class:`LoadedMission` whose ``diagnostics`` say what went wrong.

Reading rules (see ``docs/language.md``): a file larger than
``MAX_FILE_BYTES`` is refused before it is read; a NUL byte or many control
characters mean a binary file; the text must be UTF-8 (a BOM is accepted);
any other control character (a form feed outside white space, ESC, DEL, C1,
U+FFFE/U+FFFF, bidirectional overrides) is refused at its position (E007),
so nothing a mission says can reach a terminal, an SVG or a replay as a
control sequence.

Limits across files are cumulative and checked while loading: the files of
one mission total at most ``MAX_TOTAL_BYTES`` (E004, before the file that
would pass it is read), and once the files read so far hold more than
``MAX_STATEMENTS`` statements no further include is read (E023).

Include rules: ``include "PATH"`` is resolved relative to the directory of the
including file as it was named (like C's ``#include``); the path must be
relative and end in ``.mission``; after resolving symbolic links it must stay
inside the directory tree of the root mission file. A file is expanded once:
a second include of the same file (a diamond) is kept in the statements but
not expanded again. Spans name the root file as the user gave it and included
files by their path relative to the current directory (absolute when that
relative path would start with ``..``).
"""

from __future__ import annotations

import errno
import os
import re
import stat
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

from uavdsl import documents, limits
from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.grammar import ast
from uavdsl.grammar.parser import parse

__all__ = [
    "LoadedMission",
    "load",
    "load_text",
    "load_buffer",
    "decode_source",
    "control_character_problem",
    "display_path",
]

_BOM = "\ufeff"
_CONTROL_SHARE = 0.10
"""Share of control characters (other than tab, newline, CR, FF) that marks a binary file."""
_SNIFF_BYTES = 8192


@dataclass(frozen=True)
class LoadedMission:
    """The root file's statements with includes expanded, plus what it took to get them."""

    root: str
    statements: tuple[ast.Statement, ...]
    sources: Mapping[str, str]
    includes: Mapping[str, tuple[str, ...]]
    diagnostics: tuple[Diagnostic, ...] = field(default=())
    unreadable_root: Diagnostic | None = None
    """Set when the root file itself could not be read at all (missing, a directory,
    not a regular file, an operating-system error): then there is no mission to
    check, and a tool should say it could not run rather than report a problem in
    the mission. One of ``diagnostics``. ``None`` when the root was read, even if
    its bytes were then refused (binary, not UTF-8, too large) or an include
    failed: those are problems in the mission."""

    @property
    def ok(self) -> bool:
        """True when loading found no error."""
        return not any(d.is_error for d in self.diagnostics)


def load(path: str | Path) -> LoadedMission:
    """Read, parse and expand the mission file at ``path`` (never raises for user errors)."""
    root = os.fspath(path)
    return _Loader(root).run()


def load_text(text: str, path: str = "<text>") -> LoadedMission:
    """Parse mission text that is not on disk (tests, editors); includes are refused.

    The text gets the same checks as a file's (empty file, syntax), except the
    byte-level ones, which have already been passed by whoever decoded it.
    """
    loader = _Loader(path)
    loader.sources[path] = text
    problem = control_character_problem(text, path)
    if problem is not None:
        loader.diagnostics.append(problem)
        return loader.result([])
    statements = loader.parse_text(text, path, is_root=True)
    for statement in statements:
        if isinstance(statement, ast.IncludeDecl):
            loader.report(
                "E020",
                "includes are only resolved for mission files on disk",
                statement.span,
            )
    return loader.result(statements)


def decode_source(data: bytes, path: str) -> tuple[str | None, Diagnostic | None]:
    """Decode a mission file's bytes, or say why they are not mission text.

    Returns ``(text, None)`` or ``(best_effort_text_or_None, diagnostic)``; the
    best-effort text (bad bytes replaced) lets a renderer show the offending line.
    """
    nul = data.find(b"\0")
    if nul >= 0:
        line, column = _byte_position(data, nul)
        return None, Diagnostic(
            "E002",
            "this is a binary file, not mission text (it contains a NUL byte)",
            Span.point(path, line, column),
        )
    sample = data[:_SNIFF_BYTES]
    controls = sum(1 for byte in sample if (byte < 32 and byte not in b"\t\n\r\f") or byte == 127)
    if sample and controls / len(sample) > _CONTROL_SHARE:
        return None, Diagnostic(
            "E002",
            f"this is a binary file, not mission text ({controls} control characters "
            f"in its first {len(sample)} bytes)",
            Span.point(path),
        )
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line, column = _byte_position(data, error.start)
        return data.decode("utf-8", errors="replace").removeprefix(_BOM), Diagnostic(
            "E001",
            f"the file is not valid UTF-8: byte 0x{data[error.start]:02x} cannot start "
            "or continue a character here",
            Span(path, line, column, line, column + 1),
            help="save the file as UTF-8",
        )
    text = text.removeprefix(_BOM)
    return text, control_character_problem(text, path)


_FORBIDDEN = re.compile(
    "[\x00-\x08\x0b\x0e-\x1f\x7f-\x9f\ufffe\uffff\u202a-\u202e\u2066-\u2069\x0c]"
)
"""Characters a mission may not contain: C0 controls other than tab, newline and CR,
DEL, C1 controls, the noncharacters U+FFFE and U+FFFF, and the bidirectional
overrides and isolates (which can make a line read differently from how it
parses). A form feed is allowed between tokens only (the grammar's white space),
not inside a string, where it would reach SVG and terminal output."""

_NAMES = {
    0x1B: "ESC",
    0x7F: "DEL",
    0x0C: "form feed",
    0xFFFE: "a noncharacter",
    0xFFFF: "a noncharacter",
}


def control_character_problem(text: str, path: str) -> Diagnostic | None:
    """``E007`` at the first character :data:`_FORBIDDEN` allows nowhere (linear, C speed)."""
    for found in _FORBIDDEN.finditer(text):
        pos = found.start()
        line_start = text.rfind("\n", 0, pos) + 1
        if text[pos] == "\f" and not _inside_string(text[line_start:pos]):
            continue  # white space between tokens
        code = ord(text[pos])
        what = _NAMES.get(code) or (
            "a bidirectional control" if code >= 0x202A else "a control character"
        )
        line = text.count("\n", 0, pos) + 1
        column = pos - line_start + 1
        return Diagnostic(
            "E007",
            f"{what} (U+{code:04X}) is not allowed in mission text",
            Span(path, line, column, line, column + 1),
            help="delete it; a description or include path is plain text on one line",
        )
    return None


def _inside_string(prefix: str) -> bool:
    """Whether the end of ``prefix`` (the start of a line) is inside a string literal."""
    inside = escaped = False
    for ch in prefix:
        if inside:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                inside = False
        elif ch == '"':
            inside = True
        elif ch == "#":
            return False  # a comment: nothing after it is a string
    return inside


def _byte_position(data: bytes, offset: int) -> tuple[int, int]:
    """1-based line and column (in characters, a BOM not counted) of a byte offset."""
    line_start = data.rfind(b"\n", 0, offset) + 1
    line = data.count(b"\n", 0, offset) + 1
    prefix = data[line_start:offset].decode("utf-8", errors="replace")
    if line == 1:
        prefix = prefix.removeprefix(_BOM)
    return line, len(prefix) + 1


def display_path(logical: str) -> str:
    """How an included file is named in spans: relative to the cwd unless that climbs out."""
    relative = os.path.relpath(logical)
    if relative == os.pardir or relative.startswith(os.pardir + os.sep):
        return logical
    return relative


class _Loader:
    """The state of one :func:`load`: files seen, the include stack, and the findings."""

    def __init__(self, root: str):
        self.root = root
        self.sources: dict[str, str] = {}
        self.includes: dict[str, list[str]] = {}
        self.diagnostics: list[Diagnostic] = []
        self.expanded: set[str] = set()  # real paths of files already expanded
        self.names: dict[str, str] = {}  # real path -> the name used in spans
        self.tree = ""  # the real directory that included files must stay inside
        self.file_count = 0
        self.total_bytes = 0  # of every file read so far: MAX_TOTAL_BYTES
        self.statement_count = 0  # parsed so far, across files: MAX_STATEMENTS
        self.statements_reported = False
        self.unreadable_root: Diagnostic | None = None

    def report(
        self,
        code: str,
        message: str,
        span: Span,
        help: str | None = None,
        notes: tuple[tuple[str, Span], ...] = (),
    ) -> None:
        self.diagnostics.append(Diagnostic(code, message, span, help=help, notes=notes))

    def result(self, statements: list[ast.Statement]) -> LoadedMission:
        return LoadedMission(
            root=self.root,
            statements=tuple(statements),
            sources=MappingProxyType(dict(self.sources)),
            includes=MappingProxyType({k: tuple(v) for k, v in self.includes.items()}),
            diagnostics=tuple(self.diagnostics),
            unreadable_root=self.unreadable_root,
        )

    def run(self) -> LoadedMission:
        text = self.read(self.root, self.root, Span.point(self.root), is_root=True)
        if text is None:
            return self.result([])
        logical = os.path.abspath(self.root)
        # The project is the directory the root file is in, as named (symbolic links
        # in that directory's own path resolved): a symlinked root file does not
        # widen what its includes may read.
        self.tree = os.path.realpath(os.path.dirname(logical))
        real = os.path.realpath(logical)
        self.names[real] = self.root
        self.expanded.add(real)
        statements = self.parse_text(text, self.root, is_root=True)
        return self.result(self.expand(statements, self.root, logical, [(real, self.root)]))

    # -- reading

    def read(self, path: str, shown: str, where: Span, *, is_root: bool) -> str | None:
        """The decoded text of one file, or None after reporting why not."""

        def unreadable(code: str, message: str) -> None:
            self.report(code, message, where)
            if is_root:
                self.unreadable_root = self.diagnostics[-1]

        try:
            info = os.stat(path)
        except FileNotFoundError:
            unreadable("E024" if is_root else "E020", f"no such file: `{shown}`")
            return None
        except (OSError, ValueError) as error:
            unreadable("E024", f"cannot read `{shown}`: {_reason(error)}")
            return None
        if stat.S_ISDIR(info.st_mode):
            unreadable("E024", f"`{shown}` is a directory, not a mission file")
            return None
        if not stat.S_ISREG(info.st_mode):
            unreadable("E024", f"`{shown}` is not a regular file")
            return None
        if info.st_size > limits.MAX_FILE_BYTES:
            self.report(
                "E004",
                f"`{shown}` is {info.st_size} bytes; the limit is {limits.MAX_FILE_BYTES}",
                where,
            )
            return None
        if self.total_bytes + info.st_size > limits.MAX_TOTAL_BYTES:
            self.report(
                "E004",
                f"`{shown}` would bring the mission's files to "
                f"{self.total_bytes + info.st_size} bytes; the limit is {limits.MAX_TOTAL_BYTES} "
                "(MAX_TOTAL_BYTES)",
                where,
            )
            return None
        try:
            data = documents.read_bytes(path, limits.MAX_FILE_BYTES)
        except documents.DocumentError:  # replaced by a FIFO or a device since the stat
            unreadable("E024", f"`{shown}` is not a regular file")
            return None
        except OSError as error:
            unreadable("E024", f"cannot read `{shown}`: {_reason(error)}")
            return None
        if len(data) > limits.MAX_FILE_BYTES:  # the file grew after stat
            self.report("E004", f"`{shown}` is larger than {limits.MAX_FILE_BYTES} bytes", where)
            return None
        self.total_bytes += len(data)
        text, problem = decode_source(data, shown)
        if text is not None:
            self.sources[shown] = text
        if problem is not None:
            self.diagnostics.append(problem)
            return None
        return text

    def parse_text(self, text: str, shown: str, *, is_root: bool) -> list[ast.Statement]:
        try:
            statements = list(parse(text, shown).statements)
        except MissionError as error:
            self.diagnostics.extend(error.diagnostics)
            return []
        self.statement_count += len(statements)
        if is_root and not statements:
            self.report(
                "E003",
                "the mission file is empty" if not text.strip() else "the file has no statements",
                Span.point(shown),
                help="a mission starts with `mission NAME`",
            )
        return statements

    # -- includes

    def expand(
        self,
        statements: list[ast.Statement],
        shown: str,
        logical: str,
        stack: list[tuple[str, str]],
    ) -> list[ast.Statement]:
        """The statements with every include followed by the included file's statements."""
        result: list[ast.Statement] = []
        for statement in statements:
            result.append(statement)
            if isinstance(statement, ast.IncludeDecl):
                result.extend(self.include(statement, shown, logical, stack))
        return result

    def include(
        self,
        statement: ast.IncludeDecl,
        shown: str,
        logical: str,
        stack: list[tuple[str, str]],
    ) -> list[ast.Statement]:
        where = statement.span
        target = statement.path
        if os.path.isabs(target) or target.startswith(("/", "\\")) or _has_drive(target):
            self.report(
                "E022",
                f"include paths must be relative to the including file: `{target}`",
                where,
                help="write the path relative to this file's directory",
            )
            return []
        if not target.endswith(".mission"):
            self.report(
                "E025",
                f"only `.mission` files can be included: `{target}`",
                where,
            )
            return []
        child_logical = os.path.normpath(os.path.join(os.path.dirname(logical), target))
        try:
            child_real = os.path.realpath(child_logical)
        except (OSError, ValueError) as error:
            self.report("E024", f"cannot resolve `{target}`: {_reason(error)}", where)
            return []
        if not _inside(child_real, self.tree):
            self.report(
                "E022",
                f"`{target}` is outside the mission's directory `{display_path(self.tree) or '.'}`",
                where,
                help="included files must live in the root mission file's directory or below it",
            )
            return []
        child_shown = self.name_of(child_real, child_logical)
        for real, _ in stack:
            if real == child_real:
                chain = " -> ".join([*(name for _, name in stack), child_shown])
                self.add_edge(shown, child_shown)
                self.report(
                    "E021",
                    f"include cycle: {chain}",
                    where,
                    help="remove one of the includes of the cycle",
                )
                return []
        if child_real in self.expanded:  # a diamond: the file is already part of the mission
            self.add_edge(shown, child_shown)
            return []
        if len(stack) > limits.MAX_INCLUDE_DEPTH:
            self.report(
                "E023",
                f"includes are nested more than {limits.MAX_INCLUDE_DEPTH} deep",
                where,
                help="flatten the include chain",
            )
            return []
        if self.statement_count > limits.MAX_STATEMENTS:
            if not self.statements_reported:  # once: every later include is skipped alike
                self.statements_reported = True
                self.report(
                    "E023",
                    f"the mission already has more than {limits.MAX_STATEMENTS} statements "
                    f"(MAX_STATEMENTS); `{target}` and later includes are not read",
                    where,
                )
            return []
        if self.file_count >= limits.MAX_INCLUDED_FILES:
            self.report(
                "E023",
                f"a mission can include at most {limits.MAX_INCLUDED_FILES} files",
                where,
            )
            return []
        text = self.read(child_logical, child_shown, where, is_root=False)
        if text is None:
            return []
        self.add_edge(shown, child_shown)
        self.expanded.add(child_real)
        self.file_count += 1
        statements = self.parse_text(text, child_shown, is_root=False)
        return self.expand(
            statements, child_shown, child_logical, [*stack, (child_real, child_shown)]
        )

    def name_of(self, real: str, logical: str) -> str:
        """One display name per real file: the first logical path it was reached by."""
        return self.names.setdefault(real, display_path(logical))

    def add_edge(self, parent: str, child: str) -> None:
        children = self.includes.setdefault(parent, [])
        if child not in children:
            children.append(child)


def _inside(path: str, directory: str) -> bool:
    try:
        return os.path.commonpath([path, directory]) == directory
    except ValueError:  # different drives
        return False


def _has_drive(path: str) -> bool:
    return len(path) >= 2 and path[1] == ":" and path[0].isalpha()


def _reason(error: BaseException) -> str:
    if isinstance(error, OSError) and error.errno is not None:
        if error.errno == errno.EACCES:
            return "permission denied"
        return os.strerror(error.errno).lower()
    return str(error)


def load_buffer(
    path: str | Path,
    text: str,
    parse_root: Callable[[str, str], ast.MissionFile] | None = None,
) -> LoadedMission:
    """Like :func:`load`, but the root file's text is ``text`` (an editor's unsaved buffer).

    The text gets the checks of a file read from disk (size, binary content,
    empty file, syntax); its includes are read from disk relative to ``path``
    under the same rules and limits as :func:`load`'s. ``parse_root``, if
    given, parses the root text instead of :func:`~uavdsl.grammar.parser.parse`
    (same signature and result; an editor's cache that reparses only what
    changed); included files are always parsed by ``parse``.
    """
    root = os.fspath(path)
    loader = _Loader(root)
    data = text.encode("utf-8", errors="surrogatepass")
    if len(data) > limits.MAX_FILE_BYTES:
        loader.report(
            "E004",
            f"`{root}` is {len(data)} bytes; the limit is {limits.MAX_FILE_BYTES}",
            Span.point(root),
        )
        return loader.result([])
    loader.sources[root] = text
    decoded, problem = decode_source(data, root)
    if problem is not None or decoded is None:
        loader.diagnostics.append(problem)
        return loader.result([])
    logical = os.path.abspath(root)
    loader.tree = os.path.realpath(os.path.dirname(logical))
    real = os.path.realpath(logical)
    loader.names[real] = root
    loader.expanded.add(real)
    if parse_root is None:
        statements = loader.parse_text(text, root, is_root=True)
    else:
        try:
            statements = list(parse_root(text, root).statements)
        except MissionError as error:
            loader.diagnostics.extend(error.diagnostics)
            statements = []
        else:
            if not statements:  # what parse_text reports for a root without statements
                empty = not text.strip()
                loader.report(
                    "E003",
                    "the mission file is empty" if empty else "the file has no statements",
                    Span.point(root),
                    help="a mission starts with `mission NAME`",
                )
    return loader.result(loader.expand(statements, root, logical, [(real, root)]))
