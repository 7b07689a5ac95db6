"""The LSP side of ``uavdsl lsp`` (pygls): documents in, diagnostics and answers out.

Every answer comes from :mod:`uavdsl.lsp.analysis` (the front end's own
findings) or from :mod:`uavdsl.fmt`; this module only tracks open documents,
converts positions (spans count code points from 1, LSP counts the
negotiated code units from 0) and never lets an exception reach the client:
a handler that fails logs the error and answers "nothing".

Analysis runs after each change, in a worker thread, on the latest text only
(a burst of changes is analysed once); its diagnostics are published if the
document has not changed meanwhile.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import logging
import os
import traceback
from collections.abc import Callable
from typing import Any

from lsprotocol import types
from pygls.lsp.server import LanguageServer
from pygls.uris import from_fs_path, to_fs_path
from pygls.workspace.position_codec import ServerTextPosition

from uavdsl import __version__
from uavdsl.diagnostics import Diagnostic, Severity, Span
from uavdsl.lsp.analysis import Analysis, analyse, completions, file_of, suggested_fix
from uavdsl.lsp.incremental import ParseCache

__all__ = ["MissionServer", "create_server", "DEBOUNCE_SECONDS"]

DEBOUNCE_SECONDS = 0.02
"""How long a change waits for the next one before the text is analysed."""

_log = logging.getLogger(__name__)

_SYMBOL_KINDS = {
    "mission": types.SymbolKind.Module,
    "base": types.SymbolKind.Namespace,
    "relay": types.SymbolKind.Interface,
    "target": types.SymbolKind.Field,
    "waypoint": types.SymbolKind.Constant,
    "uav": types.SymbolKind.Object,
    "event": types.SymbolKind.Event,
}
_COMPLETION_KINDS = {
    "keyword": types.CompletionItemKind.Keyword,
    "objective": types.CompletionItemKind.EnumMember,
    "uav": types.CompletionItemKind.Variable,
}


class MissionServer(LanguageServer):
    """A language server that keeps the last analysis of every open mission."""

    def __init__(self) -> None:
        super().__init__("uavdsl", __version__)
        self.analyses: dict[str, Analysis] = {}
        self.named: dict[str, Analysis] = {}
        """The last analysis of each document that declared names (for completion while
        the current text does not parse)."""
        self.published: dict[str, set[str]] = {}
        """For each open document, the URIs it published diagnostics to."""
        self.pending: dict[str, asyncio.Task] = {}
        """Analyses waiting for more changes (cancelled by the next change)."""
        self.caches: dict[str, ParseCache] = {}
        self.locks: dict[str, asyncio.Lock] = {}
        self.analysed: dict[str, int | None] = {}
        """The version of each document its last published analysis saw."""
        """One analysis of a document at a time: its parse cache is not shared between threads."""

    # -- analysis

    def path_of(self, uri: str) -> str:
        return os.path.abspath(to_fs_path(uri) or uri)

    def analyse_now(self, uri: str) -> Analysis | None:
        """Analyse the document's current text and publish its diagnostics."""
        document = self.workspace.get_text_document(uri)
        version = document.version
        analysis = analyse(self.path_of(uri), document.source)
        self.accept(uri, version, analysis)
        return analysis

    async def analyse_later(self, uri: str) -> None:
        await asyncio.sleep(DEBOUNCE_SECONDS)
        # From here on the analysis is not cancelled: a worker thread cannot be stopped,
        # and the next analysis of this document waits for it (the lock).
        if self.pending.get(uri) is asyncio.current_task():
            del self.pending[uri]
        async with self.locks.setdefault(uri, asyncio.Lock()):
            document = self.workspace.text_documents.get(uri)
            if document is None:
                return  # closed meanwhile
            version, text = document.version, document.source
            if version is not None and self.analysed.get(uri) == version:
                return  # a change queued behind the last analysis, which saw this version
            cache = self.caches.setdefault(uri, ParseCache())
            try:
                analysis = await asyncio.to_thread(analyse, self.path_of(uri), text, cache)
            except Exception:  # noqa: BLE001 - a bug in the front end must not stop the server
                self.caches.pop(uri, None)
                self.report_bug("analysis")
                return
        current = self.workspace.text_documents.get(uri)
        if current is not None and current.version == version:
            self.accept(uri, version, analysis)

    def schedule(self, uri: str) -> None:
        previous = self.pending.pop(uri, None)
        if previous is not None:
            previous.cancel()
        self.pending[uri] = asyncio.ensure_future(self.analyse_later(uri))

    def accept(self, uri: str, version: int | None, analysis: Analysis) -> None:
        self.analyses[uri] = analysis
        self.analysed[uri] = version
        if analysis.loaded.statements:  # it parsed: its names are worth keeping
            self.named[uri] = analysis
        self.publish(uri, version, analysis)

    def publish(self, uri: str, version: int | None, analysis: Analysis) -> None:
        grouped: dict[str, list[types.Diagnostic]] = {uri: []}
        for diagnostic in analysis.diagnostics:
            target = from_fs_path(file_of(diagnostic.span)) or uri
            if target != uri and target in self.workspace.text_documents:
                continue  # an open included file shows its own analysis
            grouped.setdefault(target, []).append(self.lsp_diagnostic(diagnostic, analysis))
        for stale in self.published.get(uri, set()) - set(grouped):
            self.text_document_publish_diagnostics(
                types.PublishDiagnosticsParams(uri=stale, diagnostics=[])
            )
        self.published[uri] = set(grouped)
        for target, diagnostics in grouped.items():
            self.text_document_publish_diagnostics(
                types.PublishDiagnosticsParams(
                    uri=target,
                    diagnostics=diagnostics,
                    version=version if target == uri else None,
                )
            )

    def forget(self, uri: str) -> None:
        task = self.pending.pop(uri, None)
        if task is not None:
            task.cancel()
        self.analyses.pop(uri, None)
        self.named.pop(uri, None)
        self.caches.pop(uri, None)
        self.analysed.pop(uri, None)
        for target in self.published.pop(uri, set()):
            self.text_document_publish_diagnostics(
                types.PublishDiagnosticsParams(uri=target, diagnostics=[])
            )

    def current(self, uri: str) -> Analysis | None:
        """The latest analysis of an open document (analysing it if there is none yet)."""
        return self.analyses.get(uri) or self.analyse_now(uri)

    def report_bug(self, where: str) -> None:
        message = f"uavdsl lsp: internal error in {where}:\n{traceback.format_exc()}"
        _log.error(message)
        with contextlib.suppress(Exception):  # the connection itself may be gone
            self.window_log_message(
                types.LogMessageParams(type=types.MessageType.Error, message=message)
            )

    # -- positions

    def lines_of(self, path: str, analysis: Analysis) -> list[str]:
        uri = from_fs_path(path)
        document = self.workspace.text_documents.get(uri) if uri else None
        if document is not None:
            return list(document.lines)
        for shown, text in analysis.loaded.sources.items():
            if os.path.abspath(shown) == path:
                return text.splitlines(True)
        return []

    def lsp_range(self, span: Span, analysis: Analysis) -> types.Range:
        lines = self.lines_of(file_of(span), analysis)
        start_line, end_line = max(span.line - 1, 0), max(span.end_line - 1, 0)
        plain = types.Range(
            types.Position(start_line, max(span.column - 1, 0)),
            types.Position(end_line, max(span.end_column - 1, 0)),
        )
        try:
            return self.workspace.position_codec.range_to_client_units(lines, plain)
        except Exception:  # noqa: BLE001 - a span past the end of the text
            return plain

    def location(self, span: Span, analysis: Analysis) -> types.Location:
        uri = from_fs_path(file_of(span)) or span.file
        return types.Location(uri=uri, range=self.lsp_range(span, analysis))

    def position(self, uri: str, position: types.Position) -> tuple[int, int]:
        """The 1-based line and column (code points) of an LSP position in a document."""
        document = self.workspace.get_text_document(uri)
        server: ServerTextPosition = document.position_from_client_units(position)
        return server.line + 1, server.character + 1

    def lsp_diagnostic(self, diagnostic: Diagnostic, analysis: Analysis) -> types.Diagnostic:
        message = diagnostic.message
        if diagnostic.help:
            message += f"\nhelp: {diagnostic.help}"
        fix = suggested_fix(diagnostic)
        return types.Diagnostic(
            range=self.lsp_range(diagnostic.span, analysis),
            message=message,
            severity=types.DiagnosticSeverity.Error
            if diagnostic.severity is Severity.ERROR
            else types.DiagnosticSeverity.Warning,
            code=diagnostic.code,
            source="uavdsl",
            related_information=[
                types.DiagnosticRelatedInformation(self.location(span, analysis), note)
                for note, span in diagnostic.notes
            ]
            or None,
            data={"fix": fix} if fix else None,
        )


def _guarded(where: str) -> Callable:
    """Answer ``None`` (and log the traceback) when a handler fails, instead of crashing."""

    def wrap(handler: Callable) -> Callable:
        @functools.wraps(handler)
        def run(server: MissionServer, params: Any) -> Any:
            try:
                return handler(server, params)
            except Exception:  # noqa: BLE001 - a broken document never crashes the server
                server.report_bug(where)
                return None

        return run

    return wrap


def create_server() -> MissionServer:
    """A server with every feature registered (start it with ``start_io()``)."""
    server = MissionServer()

    @server.feature(types.TEXT_DOCUMENT_DID_OPEN)
    @_guarded("didOpen")
    def did_open(ls: MissionServer, params: types.DidOpenTextDocumentParams) -> None:
        ls.schedule(params.text_document.uri)

    @server.feature(types.TEXT_DOCUMENT_DID_CHANGE)
    @_guarded("didChange")
    def did_change(ls: MissionServer, params: types.DidChangeTextDocumentParams) -> None:
        ls.schedule(params.text_document.uri)

    @server.feature(types.TEXT_DOCUMENT_DID_SAVE)
    @_guarded("didSave")
    def did_save(ls: MissionServer, params: types.DidSaveTextDocumentParams) -> None:
        for uri in list(ls.workspace.text_documents):  # an included file may have changed
            ls.analysed.pop(uri, None)
            ls.schedule(uri)

    @server.feature(types.TEXT_DOCUMENT_DID_CLOSE)
    @_guarded("didClose")
    def did_close(ls: MissionServer, params: types.DidCloseTextDocumentParams) -> None:
        ls.forget(params.text_document.uri)

    @server.feature(types.TEXT_DOCUMENT_HOVER)
    @_guarded("hover")
    def hover(ls: MissionServer, params: types.HoverParams) -> types.Hover | None:
        uri = params.text_document.uri
        analysis = ls.current(uri)
        found = analysis.name_at(ls.path_of(uri), *ls.position(uri, params.position))
        text = analysis.hover(found.name) if found else None
        if text is None:
            return None
        return types.Hover(
            contents=types.MarkupContent(kind=types.MarkupKind.Markdown, value=text),
            range=ls.lsp_range(found.span, analysis),
        )

    @server.feature(types.TEXT_DOCUMENT_DEFINITION)
    @_guarded("definition")
    def definition(ls: MissionServer, params: types.DefinitionParams) -> types.Location | None:
        uri = params.text_document.uri
        analysis = ls.current(uri)
        line, column = ls.position(uri, params.position)
        path = ls.path_of(uri)
        found = analysis.name_at(path, line, column)
        if found is not None and found.name in analysis.declarations:
            return ls.location(analysis.declarations[found.name].span, analysis)
        included = analysis.include_at(path, line, column)
        if included is not None and os.path.isfile(included):
            start = types.Position(0, 0)
            return types.Location(from_fs_path(included) or included, types.Range(start, start))
        return None

    @server.feature(types.TEXT_DOCUMENT_REFERENCES)
    @_guarded("references")
    def references(ls: MissionServer, params: types.ReferenceParams) -> list[types.Location]:
        uri = params.text_document.uri
        analysis = ls.current(uri)
        found = analysis.name_at(ls.path_of(uri), *ls.position(uri, params.position))
        if found is None:
            return []
        include = params.context.include_declaration
        return [
            ls.location(o.span, analysis)
            for o in analysis.references(found.name, declaration=include)
        ]

    @server.feature(types.TEXT_DOCUMENT_DOCUMENT_SYMBOL)
    @_guarded("documentSymbol")
    def document_symbol(
        ls: MissionServer, params: types.DocumentSymbolParams
    ) -> list[types.DocumentSymbol]:
        uri = params.text_document.uri
        analysis = ls.current(uri)
        return [
            types.DocumentSymbol(
                name=symbol.name,
                detail=symbol.detail or None,
                kind=_SYMBOL_KINDS.get(symbol.kind, types.SymbolKind.Variable),
                range=ls.lsp_range(symbol.span, analysis),
                selection_range=ls.lsp_range(symbol.selection, analysis),
            )
            for symbol in analysis.symbols(ls.path_of(uri))
        ]

    @server.feature(
        types.TEXT_DOCUMENT_COMPLETION,
        types.CompletionOptions(trigger_characters=[" ", ":", ","]),
    )
    @_guarded("completion")
    def completion(ls: MissionServer, params: types.CompletionParams) -> types.CompletionList:
        uri = params.text_document.uri
        document = ls.workspace.get_text_document(uri)
        position = document.position_from_client_units(params.position)
        lines = [line.rstrip("\r\n") for line in document.lines]
        known = ls.named.get(uri)
        if known is None:  # opened broken: the names of the text without the line being typed
            others = [line if i != position.line else "" for i, line in enumerate(lines)]
            known = analyse(ls.path_of(uri), "\n".join(others))
        items = [
            types.CompletionItem(
                label=c.label,
                kind=_COMPLETION_KINDS.get(c.kind, types.CompletionItemKind.Reference),
                detail=c.detail or None,
            )
            for c in completions(lines, position.line, position.character, known)
        ]
        return types.CompletionList(is_incomplete=False, items=items)

    @server.feature(types.TEXT_DOCUMENT_FORMATTING)
    @_guarded("formatting")
    def formatting(
        ls: MissionServer, params: types.DocumentFormattingParams
    ) -> list[types.TextEdit] | None:
        from uavdsl.diagnostics import MissionError
        from uavdsl.fmt import format_source

        uri = params.text_document.uri
        document = ls.workspace.get_text_document(uri)
        try:
            formatted = format_source(document.source, ls.path_of(uri))
        except MissionError:
            return None  # a syntax error: the diagnostics say where; nothing is changed
        if formatted == document.source:
            return []
        lines = document.lines
        end = types.Position(len(lines), 0)
        return [types.TextEdit(types.Range(types.Position(0, 0), end), formatted)]

    @server.feature(
        types.TEXT_DOCUMENT_CODE_ACTION,
        types.CodeActionOptions(code_action_kinds=[types.CodeActionKind.QuickFix]),
    )
    @_guarded("codeAction")
    def code_action(ls: MissionServer, params: types.CodeActionParams) -> list[types.CodeAction]:
        uri = params.text_document.uri
        actions = []
        for diagnostic in params.context.diagnostics:
            data = diagnostic.data if isinstance(diagnostic.data, dict) else {}
            fix = data.get("fix")
            if not isinstance(fix, str) or diagnostic.source != "uavdsl":
                continue
            actions.append(
                types.CodeAction(
                    title=f"Replace with `{fix}`",
                    kind=types.CodeActionKind.QuickFix,
                    diagnostics=[diagnostic],
                    is_preferred=True,
                    edit=types.WorkspaceEdit(
                        changes={uri: [types.TextEdit(range=diagnostic.range, new_text=fix)]}
                    ),
                )
            )
        return actions

    return server
