"""What the language server knows about one open mission, computed by the front end.

:func:`analyse` runs exactly what ``uavdsl lint`` runs on a file (the loader,
with the editor's unsaved text as the root and its includes read from disk,
then the checks and lint) and indexes the result for the editor: where each
name is declared and used, across includes. Hover, definitions, references,
the outline, completion and quick fixes are answered from that index, from
the checked :class:`~uavdsl.model.Mission` and from the grammar itself; no
check is repeated here. Positions are :class:`~uavdsl.diagnostics.Span`
values (1-based, code points); the protocol layer converts them.
"""

from __future__ import annotations

import dataclasses
import functools
import os
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

from uavdsl.checks.files import FileReport, check_loaded
from uavdsl.checks.lint import earliest_arrival
from uavdsl.diagnostics import Diagnostic, Span
from uavdsl.grammar import ast
from uavdsl.grammar.loader import LoadedMission, load_buffer
from uavdsl.grammar.syntax import build_parser, keyword_terminals
from uavdsl.lsp.incremental import ParseCache
from uavdsl.model import Mission, squared_distance

__all__ = [
    "Analysis",
    "Completion",
    "Declaration",
    "Occurrence",
    "Symbol",
    "analyse",
    "completions",
    "file_of",
    "suggested_fix",
]

DECLARED_KINDS = ("base", "relay", "target", "waypoint", "uav")
_SUGGESTION = re.compile(r"did you mean `([^`]+)`\?")


def file_of(span: Span) -> str:
    """The absolute path of the file a span is in (spans name files relative to the cwd)."""
    return os.path.abspath(span.file)


@dataclass(frozen=True)
class Declaration:
    """A declared name: its kind, the span of the name, and the place as written."""

    name: str
    kind: str
    span: Span
    statement: Span
    place: str | None


@dataclass(frozen=True)
class Occurrence:
    """One appearance of a name in the mission (its declaration or a use)."""

    name: str
    span: Span
    declaration: bool


@dataclass(frozen=True)
class Symbol:
    """An entry of a file's outline."""

    name: str
    kind: str
    detail: str
    span: Span
    selection: Span


@dataclass(frozen=True)
class Completion:
    label: str
    kind: str
    """``keyword``, a declared kind (``relay``, ``uav``...), or ``objective``."""
    detail: str = ""


@dataclass(frozen=True)
class Analysis:
    """The front end's findings for one root file, indexed by name and by position."""

    path: str
    loaded: LoadedMission
    report: FileReport

    @functools.cached_property
    def _index(self) -> _Index:
        # Built on the first question, not with the diagnostics: after a change to a
        # large file the diagnostics are published without waiting for it.
        return _index(self.loaded.statements)

    @property
    def declarations(self) -> Mapping[str, Declaration]:
        return self._index.declarations

    @property
    def occurrences(self) -> tuple[Occurrence, ...]:
        return self._index.occurrences

    @property
    def includes(self) -> tuple[tuple[Span, str], ...]:
        """Each ``include`` statement's span and the absolute path of the file it names."""
        return self._index.includes

    @property
    def mission(self) -> Mission | None:
        return self.report.mission

    @property
    def diagnostics(self) -> tuple[Diagnostic, ...]:
        return self.report.diagnostics

    @functools.cached_property
    def _by_line(self) -> dict[tuple[str, int], list[Occurrence]]:
        index: dict[tuple[str, int], list[Occurrence]] = {}
        for occurrence in self.occurrences:
            index.setdefault((file_of(occurrence.span), occurrence.span.line), []).append(
                occurrence
            )
        return index

    def name_at(self, path: str, line: int, column: int) -> Occurrence | None:
        """The name under a position (1-based line and column), if any."""
        for occurrence in self._by_line.get((os.path.abspath(path), line), ()):
            if occurrence.span.column <= column <= occurrence.span.end_column:
                return occurrence
        return None

    def include_at(self, path: str, line: int, column: int) -> str | None:
        """The file an ``include`` under the position names."""
        where = os.path.abspath(path)
        for span, target in self.includes:
            if file_of(span) == where and span.line == line and column >= span.column:
                return target
        return None

    def references(self, name: str, *, declaration: bool = True) -> list[Occurrence]:
        return [
            o for o in self.occurrences if o.name == name and (declaration or not o.declaration)
        ]

    def hover(self, name: str) -> str | None:
        """Markdown describing a declared name: kind, place, radio neighbours, reachability."""
        declaration = self.declarations.get(name)
        if declaration is None:
            return None
        lines = [f"**{declaration.kind}** `{name}`"]
        mission = self.mission
        point = mission.position.get(name) if mission is not None else None
        where = f"at `{declaration.place}`" if declaration.place else ""
        if point is not None and declaration.place != _label(point):
            where += f" = `{_label(point)}`"
        if declaration.kind == "uav" and where:
            where = "starts " + where
        if where:
            lines.append(where)
        span = declaration.span
        lines.append(f"declared in `{os.path.basename(span.file)}` line {span.line}")
        if mission is not None and point is not None:
            if declaration.kind in ("base", "relay"):
                lines.append(_radio_neighbours(mission, name))
            elif declaration.kind == "target":
                lines.append(_reachable_by(mission, name))
        return "  \n".join(lines)

    def symbols(self, path: str) -> list[Symbol]:
        """The outline of one file: mission, base, relays, targets, waypoints, UAVs, events."""
        where = os.path.abspath(path)
        source = self.loaded.sources.get(self.path, "")
        result: list[Symbol] = []
        for statement in self.loaded.statements:
            if file_of(statement.span) != where:
                continue
            if isinstance(statement, ast.MissionDecl):
                detail = statement.description or ""
                result.append(
                    Symbol(
                        statement.name.value, "mission", detail, statement.span, statement.name.span
                    )
                )
            elif isinstance(statement, ast.ObjectDecl | ast.UavDecl):
                kind = statement.kind if isinstance(statement, ast.ObjectDecl) else "uav"
                detail = f"{kind} at {_written(statement.at)}"
                result.append(
                    Symbol(statement.name.value, kind, detail, statement.span, statement.name.span)
                )
            elif isinstance(statement, ast.EventDecl):
                text = (
                    _slice(source, statement.span) if file_of(statement.span) == self.path else ""
                )
                label = (
                    " ".join(text.split()) or f"at step {statement.step.value}: {statement.kind}"
                )
                result.append(
                    Symbol(label, "event", statement.kind, statement.span, statement.span)
                )
        return result


def _label(point: tuple[int, int]) -> str:
    return f"({point[0]}, {point[1]})"


def _written(place: ast.Place) -> str:
    return place.value if isinstance(place, ast.Name) else _label(place.point)


def _slice(text: str, span: Span) -> str:
    lines = text.split("\n")
    if not 1 <= span.line <= len(lines):
        return ""
    if span.line == span.end_line:
        return lines[span.line - 1][span.column - 1 : span.end_column - 1]
    parts = [lines[span.line - 1][span.column - 1 :], *lines[span.line : span.end_line - 1]]
    if span.end_line <= len(lines):
        parts.append(lines[span.end_line - 1][: span.end_column - 1])
    return "\n".join(parts)


def _radio_neighbours(mission: Mission, name: str) -> str:
    here = mission.position[name]
    reach = mission.radio_range * mission.radio_range
    near = [
        n
        for n in (mission.base, *mission.relays)
        if n != name and squared_distance(here, mission.position[n]) <= reach
    ]
    listed = ", ".join(f"`{n}`" for n in near) if near else "none"
    return f"radio neighbours (radio range {mission.radio_range}): {listed}"


def _reachable_by(mission: Mission, name: str) -> str:
    here = mission.position[name]
    steps = []
    for uav in mission.uavs:
        arrival = earliest_arrival(mission, [mission.position[uav]]).get(here)
        if arrival is not None:
            steps.append(f"`{uav}` ({arrival} {'step' if arrival == 1 else 'steps'})")
    if not steps:
        return "no UAV can reach it"
    return "reachable by " + ", ".join(steps)


def _names(statement: ast.Statement) -> list[tuple[ast.Name, bool]]:
    """Every object name in a statement, with whether it is declared there.

    The statements of a large mission (declarations) take the direct path; any
    other statement, including kinds this module has never heard of, is walked.
    """
    if isinstance(statement, ast.ObjectDecl | ast.UavDecl):
        at = statement.at
        return (
            [(statement.name, True), (at, False)]
            if type(at) is ast.Name
            else [(statement.name, True)]
        )
    if isinstance(statement, ast.OptimizeDecl | ast.MissionDecl | ast.LatticeDecl):
        return []  # objectives and the mission's own name are not object names
    declared = getattr(statement, "name", None)
    found = [(declared, True)] if isinstance(declared, ast.Name) else []
    return found + [(n, False) for n in _uses(statement, skip=declared)]


def _uses(value: object, skip: object) -> Iterator[ast.Name]:
    if isinstance(value, ast.Name):
        if value is not skip:
            yield value
    elif isinstance(value, tuple):
        for item in value:
            yield from _uses(item, skip)
    elif dataclasses.is_dataclass(value) and not isinstance(value, type | ast.Coord):
        for field in dataclasses.fields(value):
            yield from _uses(getattr(value, field.name), skip)


def analyse(path: str, text: str, cache: ParseCache | None = None) -> Analysis:
    """Load (``text`` as the root, includes from disk), check and lint, then index the result.

    With a ``cache`` (one per document, used by one thread at a time) only the
    statements around what changed since its last text are parsed again.
    """
    path = os.path.abspath(path)
    loaded = load_buffer(path, text, cache.parse if cache is not None else None)
    return Analysis(path, loaded, check_loaded(loaded, lint=True))


@dataclass(frozen=True)
class _Index:
    declarations: Mapping[str, Declaration]
    occurrences: tuple[Occurrence, ...]
    includes: tuple[tuple[Span, str], ...]


def _index(statements: Sequence[ast.Statement]) -> _Index:
    """Where every name is declared and used, and what every include names."""
    declarations: dict[str, Declaration] = {}
    occurrences: list[Occurrence] = []
    includes: list[tuple[Span, str]] = []
    for statement in statements:
        if isinstance(statement, ast.IncludeDecl):
            base = os.path.dirname(file_of(statement.span))
            includes.append((statement.span, os.path.normpath(os.path.join(base, statement.path))))
            continue
        for name, declared in _names(statement):
            occurrences.append(Occurrence(name.value, name.span, declared))
            if declared and name.value not in declarations:
                kind = statement.kind if isinstance(statement, ast.ObjectDecl) else "uav"
                place = _written(statement.at)  # type: ignore[union-attr]
                declarations[name.value] = Declaration(
                    name.value, kind, name.span, statement.span, place
                )
    return _Index(declarations, tuple(occurrences), tuple(includes))


def suggested_fix(diagnostic: Diagnostic) -> str | None:
    """The replacement a diagnostic suggests ("did you mean `x`?"), for a quick fix."""
    for text in (diagnostic.help or "", diagnostic.message):
        found = _SUGGESTION.search(text)
        if found:
            return found.group(1)
    return None


# -- completion ----------------------------------------------------------------------

_PLACE_WORDS = frozenset({"at", "to", "link", "nofly", "block", "unblock", "--"})
_UAV_WORDS = frozenset({"abort", "lose", "divert"})
_NODE_WORDS = frozenset({"fail", "repair"})


@functools.cache
def _completion_parser():
    """A parser of its own: completion feeds it partial statements while others parse."""
    parser = build_parser()
    parser.options.transformer.path = "<completion>"
    words = {terminal: word for word, terminal in keyword_terminals(parser).items()}
    return parser, words


def _statement_prefix(lines: Sequence[str], line: int, column: int) -> str:
    """The text of the statement under the cursor up to it (continuation lines included)."""
    current = lines[line][:column] if line < len(lines) else ""
    start = line
    while start > 0:
        previous = lines[start - 1].split("#", 1)[0].rstrip()
        if previous.endswith(",") or previous.count("(") > previous.count(")"):
            start -= 1
        else:
            break
    return "\n".join([*(lines[i].split("#", 1)[0] for i in range(start, line)), current])


def completions(
    lines: Sequence[str], line: int, column: int, analysis: Analysis | None
) -> list[Completion]:
    """What may be typed at ``(line, column)`` (0-based): the grammar decides, names fill in.

    The statement's text before the cursor (without the word being typed) is
    fed to the mission parser, which says which terminals may come next: its
    keywords are offered, and when a name may come, the declared names that
    fit the word before it (places after ``at``/``--``/``to``, UAVs after
    ``abort``/``lose``/``divert``, radio nodes after ``fail``/``repair``,
    objectives after ``optimize``).
    """
    prefix = _statement_prefix(lines, line, column)
    prefix = re.sub(r"[A-Za-z_][A-Za-z0-9_]*$", "", prefix)
    if prefix.count('"') % 2 or "#" in prefix.rsplit("\n", 1)[-1]:
        return []  # inside a string or a comment
    parser, words = _completion_parser()
    try:
        state = parser.parse_interactive(prefix)
        state.exhaust_lexer()
        accepted = state.accepts()
    except Exception:  # noqa: BLE001 - a prefix the grammar rejects gets no completion
        return []
    found = [Completion(words[t], "keyword") for t in sorted(accepted) if t in words]
    if "NAME" in accepted:
        found += _name_completions(prefix, analysis)
    return found


def _name_completions(prefix: str, analysis: Analysis | None) -> list[Completion]:
    tokens = re.findall(r"--|[A-Za-z_][A-Za-z0-9_]*", prefix)
    keyword = next(
        (
            t
            for t in reversed(tokens)
            if t in _PLACE_WORDS | _UAV_WORDS | _NODE_WORDS | {"optimize"}
        ),
        None,
    )
    if keyword == "optimize":
        used = set(tokens)
        return [Completion(o, "objective") for o in ast.OBJECTIVES if o not in used]
    if analysis is None or (tokens and tokens[-1] in DECLARED_KINDS):
        return []  # a new name is being declared
    if keyword in _UAV_WORDS and tokens[-1] != "to":
        kinds: tuple[str, ...] = ("uav",)
    elif keyword in _NODE_WORDS:
        kinds = ("base", "relay", "uav")
    elif keyword in _PLACE_WORDS:
        kinds = ("base", "relay", "target", "waypoint")
    else:
        kinds = DECLARED_KINDS
    return [
        Completion(d.name, d.kind, f"{d.kind} at {d.place}")
        for d in analysis.declarations.values()
        if d.kind in kinds
    ]
