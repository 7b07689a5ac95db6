"""The language server driven over stdio by a real LSP client (pytest-lsp), as an editor would.

One server process serves the whole module; each test opens its own documents.
"""

from __future__ import annotations

import asyncio
import sys
from pathlib import Path

import pytest
import pytest_lsp
from lsprotocol import types
from pygls.uris import from_fs_path
from pytest_lsp import ClientServerConfig, LanguageClient

from uavdsl.fmt import format_source

pytestmark = pytest.mark.asyncio(loop_scope="module")

ROOT = Path(__file__).resolve().parents[2]
TIMEOUT = 30

RANGES = "radio range 7\nmove range 3\n"
MISSION = """mission demo
include "parts/area.mission"
base hb at (0, 0)
relay r1 at (6, 0)
relay r2 at (12, 0)
target t1  at (12, 6)
target far at (90, 90)
uav u1 at hb
uav u2 at r1
at step 3: fail r2
"""


@pytest_lsp.fixture(
    scope="module",
    config=ClientServerConfig(server_command=[sys.executable, "-m", "uavdsl", "lsp"]),
)
async def client(lsp_client: LanguageClient):
    await lsp_client.initialize_session(
        types.InitializeParams(capabilities=pytest_lsp.client_capabilities("visual-studio-code"))
    )
    yield
    await lsp_client.shutdown_session()


@pytest.fixture
def project(tmp_path: Path) -> Path:
    (tmp_path / "parts").mkdir()
    (tmp_path / "parts" / "area.mission").write_text(
        RANGES + "waypoints from (0, 0) to (12, 6) step 3\nwaypoint gate at (6, 6)\n"
    )
    (tmp_path / "demo.mission").write_text(MISSION)
    return tmp_path


def uri_of(path: Path) -> str:
    return from_fs_path(str(path))


async def diagnostics_after(client: LanguageClient, uri: str, send) -> list[types.Diagnostic]:
    """Send something, then wait for the diagnostics the server publishes for ``uri``."""
    client.diagnostics.pop(uri, None)
    send()

    async def arrived() -> list[types.Diagnostic]:
        while uri not in client.diagnostics:
            await client.wait_for_notification(types.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
        return list(client.diagnostics[uri])

    return await asyncio.wait_for(arrived(), TIMEOUT)


async def open_document(client: LanguageClient, path: Path, text: str | None = None):
    uri = uri_of(path)
    text = path.read_text() if text is None else text
    params = types.DidOpenTextDocumentParams(
        types.TextDocumentItem(uri=uri, language_id="uavdsl", version=1, text=text)
    )
    return uri, await diagnostics_after(client, uri, lambda: client.text_document_did_open(params))


async def change_document(client: LanguageClient, uri: str, version: int, text: str):
    params = types.DidChangeTextDocumentParams(
        text_document=types.VersionedTextDocumentIdentifier(uri=uri, version=version),
        content_changes=[types.TextDocumentContentChangeWholeDocument(text=text)],
    )
    return await diagnostics_after(client, uri, lambda: client.text_document_did_change(params))


def close_document(client: LanguageClient, uri: str) -> None:
    client.text_document_did_close(
        types.DidCloseTextDocumentParams(types.TextDocumentIdentifier(uri))
    )


def at(line: int, character: int) -> types.Position:
    return types.Position(line=line, character=character)


def doc(uri: str) -> types.TextDocumentIdentifier:
    return types.TextDocumentIdentifier(uri=uri)


async def test_open_publishes_the_lint_diagnostics_with_codes_help_and_severity(
    client: LanguageClient, project: Path
) -> None:
    uri, found = await open_document(client, project / "demo.mission")
    by_code = {d.code: d for d in found}
    assert set(by_code) == {"W101"}
    warning = by_code["W101"]
    assert warning.severity == types.DiagnosticSeverity.Warning
    assert warning.source == "uavdsl"
    assert warning.message.startswith("no UAV can reach target `far`")
    assert "\nhelp: add waypoints or a `link` towards it" in warning.message
    assert warning.range == types.Range(at(6, 7), at(6, 10))
    close_document(client, uri)


async def test_a_change_is_analysed_as_unsaved_text_with_includes_from_disk(
    client: LanguageClient, project: Path
) -> None:
    uri, _ = await open_document(client, project / "demo.mission")
    edited = MISSION.replace("uav u2 at r1", "uav u2 at gaet")
    found = await change_document(client, uri, 2, edited)
    (error,) = [d for d in found if d.code == "E102"]
    assert error.severity == types.DiagnosticSeverity.Error
    assert error.message == "unknown name `gaet`\nhelp: did you mean `gate`?"
    assert error.range == types.Range(at(8, 10), at(8, 14))
    assert (project / "demo.mission").read_text() == MISSION  # nothing was written

    fixed = await change_document(client, uri, 3, MISSION.replace("target far at (90, 90)\n", ""))
    assert fixed == []
    close_document(client, uri)


async def test_the_did_you_mean_suggestion_is_a_quick_fix(
    client: LanguageClient, project: Path
) -> None:
    uri, found = await open_document(
        client, project / "demo.mission", MISSION.replace("uav u2 at r1", "uav u2 at gaet")
    )
    (error,) = [d for d in found if d.code == "E102"]
    actions = await client.text_document_code_action_async(
        types.CodeActionParams(
            text_document=doc(uri),
            range=error.range,
            context=types.CodeActionContext(diagnostics=[error]),
        )
    )
    (action,) = actions
    assert action.kind == types.CodeActionKind.QuickFix
    assert list(action.edit.changes[uri]) == [types.TextEdit(range=error.range, new_text="gate")]
    close_document(client, uri)


async def test_hover_on_a_relay_lists_its_radio_neighbours(
    client: LanguageClient, project: Path
) -> None:
    uri, _ = await open_document(client, project / "demo.mission")
    hover = await client.text_document_hover_async(
        types.HoverParams(text_document=doc(uri), position=at(3, 7))
    )
    text = hover.contents.value
    assert text.startswith("**relay** `r1`")
    assert "at `(6, 0)`" in text
    assert "radio neighbours (radio range 7): `hb`, `r2`" in text
    assert hover.range == types.Range(at(3, 6), at(3, 8))
    close_document(client, uri)


async def test_hover_on_a_target_says_which_uavs_can_reach_it(
    client: LanguageClient, project: Path
) -> None:
    uri, _ = await open_document(client, project / "demo.mission")
    reachable = await client.text_document_hover_async(
        types.HoverParams(text_document=doc(uri), position=at(5, 8))
    )
    assert "reachable by `u1` (6 steps), `u2` (4 steps)" in reachable.contents.value
    unreachable = await client.text_document_hover_async(
        types.HoverParams(text_document=doc(uri), position=at(6, 8))
    )
    assert "no UAV can reach it" in unreachable.contents.value
    nothing = await client.text_document_hover_async(
        types.HoverParams(text_document=doc(uri), position=at(0, 2))
    )
    assert nothing is None
    close_document(client, uri)


async def test_definition_of_a_name_declared_in_an_included_file(
    client: LanguageClient, project: Path
) -> None:
    uri, _ = await open_document(client, project / "demo.mission", MISSION + "uav u3 at gate\n")
    location = await client.text_document_definition_async(
        types.DefinitionParams(text_document=doc(uri), position=at(10, 11))
    )
    assert location.uri == uri_of(project / "parts" / "area.mission")
    assert location.range == types.Range(at(3, 9), at(3, 13))
    include = await client.text_document_definition_async(
        types.DefinitionParams(text_document=doc(uri), position=at(1, 12))
    )
    assert include.uri == uri_of(project / "parts" / "area.mission")
    close_document(client, uri)


async def test_references_of_a_name_across_the_file(client: LanguageClient, project: Path) -> None:
    uri, _ = await open_document(client, project / "demo.mission")
    found = await client.text_document_references_async(
        types.ReferenceParams(
            text_document=doc(uri),
            position=at(2, 6),
            context=types.ReferenceContext(include_declaration=True),
        )
    )
    assert sorted((loc.range.start.line, loc.range.start.character) for loc in found) == [
        (2, 5),
        (7, 10),
    ]
    close_document(client, uri)


async def test_the_outline_lists_base_relays_targets_uavs_and_events(
    client: LanguageClient, project: Path
) -> None:
    uri, _ = await open_document(client, project / "demo.mission")
    symbols = await client.text_document_document_symbol_async(
        types.DocumentSymbolParams(text_document=doc(uri))
    )
    assert [(s.name, s.kind) for s in symbols] == [
        ("demo", types.SymbolKind.Module),
        ("hb", types.SymbolKind.Namespace),
        ("r1", types.SymbolKind.Interface),
        ("r2", types.SymbolKind.Interface),
        ("t1", types.SymbolKind.Field),
        ("far", types.SymbolKind.Field),
        ("u1", types.SymbolKind.Object),
        ("u2", types.SymbolKind.Object),
        ("at step 3: fail r2", types.SymbolKind.Event),
    ]
    assert symbols[2].detail == "relay at (6, 0)"
    close_document(client, uri)


async def complete(client: LanguageClient, uri: str, position: types.Position) -> list[str]:
    result = await client.text_document_completion_async(
        types.CompletionParams(text_document=doc(uri), position=position)
    )
    return [item.label for item in result.items]


async def test_completion_offers_keywords_and_names_where_they_fit(
    client: LanguageClient, project: Path
) -> None:
    uri, _ = await open_document(client, project / "demo.mission")
    text = MISSION + "uav u3 at \nat step 4: \nat step 5: abort \nrad\n"
    await change_document(client, uri, 2, text)  # as typed: the names known before stay known
    places = await complete(client, uri, at(10, 10))
    assert places == ["gate", "hb", "r1", "r2", "t1", "far"]  # in declaration order
    events = await complete(client, uri, at(11, 11))
    assert {"abort", "block", "divert", "fail", "lose", "repair", "unblock"} <= set(events)
    assert "hb" not in events and "mission" not in events
    assert await complete(client, uri, at(12, 17)) == ["u1", "u2"]
    starts = await complete(client, uri, at(13, 3))
    assert {"radio", "relay", "uav", "mission", "at"} <= set(starts)
    assert "hb" not in starts
    close_document(client, uri)


async def test_formatting_returns_the_formatters_layout(
    client: LanguageClient, project: Path
) -> None:
    ugly = MISSION.replace("(0, 0)", "( 0,0 )").replace("uav u1", "uav   u1")
    uri, _ = await open_document(client, project / "demo.mission", ugly)
    options = types.FormattingOptions(tab_size=4, insert_spaces=True)
    (edit,) = await client.text_document_formatting_async(
        types.DocumentFormattingParams(text_document=doc(uri), options=options)
    )
    assert edit.new_text == format_source(ugly) == MISSION
    assert edit.range.start == at(0, 0)
    broken = await change_document(client, uri, 2, "mission m\nbase hb at (0,\n")
    assert [d.code for d in broken] == ["E014"]
    none = await client.text_document_formatting_async(
        types.DocumentFormattingParams(text_document=doc(uri), options=options)
    )
    assert not none
    close_document(client, uri)


BROKEN_DOCUMENTS = [
    "",
    "\0\0\0binary",
    'mission "unterminated',
    "mission m\nbase hb at (0,",
    "((((((((((((((((((((",
    "at step 99999999999999999999999: fail x",
    "mission m\n" + "relay r at r\n" * 3,
    'mission m\ninclude "/etc/passwd"\ninclude "../../x.mission"\ninclude "self.mission"\n',
    "\ufeff\u202e\x1b[31m mission é\r\n\r",
    "mission m\n" + "x" * 5000,
]


async def test_broken_documents_never_crash_the_server(
    client: LanguageClient, project: Path
) -> None:
    uri, _ = await open_document(client, project / "self.mission", BROKEN_DOCUMENTS[0])
    for version, text in enumerate(BROKEN_DOCUMENTS[1:] + BROKEN_DOCUMENTS[:1], start=2):
        found = await change_document(client, uri, version, text)
        assert all(d.code and d.source == "uavdsl" for d in found)
        for line in range(3):
            for character in (0, 3, 12):
                position = at(line, character)
                await client.text_document_hover_async(types.HoverParams(doc(uri), position))
                await client.text_document_completion_async(
                    types.CompletionParams(text_document=doc(uri), position=position)
                )
                await client.text_document_definition_async(
                    types.DefinitionParams(text_document=doc(uri), position=position)
                )
        await client.text_document_document_symbol_async(types.DocumentSymbolParams(doc(uri)))
        await client.text_document_formatting_async(
            types.DocumentFormattingParams(doc(uri), types.FormattingOptions(4, True))
        )
    # still answering, with the right answer, after all of that
    await change_document(
        client, uri, 100, MISSION.replace('include "parts/area.mission"\n', RANGES)
    )
    hover = await client.text_document_hover_async(types.HoverParams(doc(uri), at(4, 7)))
    assert hover.contents.value.startswith("**relay** `r1`")
    assert client.error is None
    assert [m.message for m in client.log_messages if "internal error" in m.message] == []
    close_document(client, uri)


async def test_a_problem_in_an_included_file_is_shown_in_that_file(
    client: LanguageClient, project: Path
) -> None:
    part = project / "parts" / "area.mission"
    part.write_text(part.read_text() + "relay r9 at nowhere\n")
    part_uri = uri_of(part)
    client.diagnostics.pop(part_uri, None)
    uri, found = await open_document(client, project / "demo.mission")
    assert found == []  # the root itself is fine (and with an error, lint does not run)

    async def included() -> list[types.Diagnostic]:
        while part_uri not in client.diagnostics:
            await client.wait_for_notification(types.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
        return list(client.diagnostics[part_uri])

    (error,) = await asyncio.wait_for(included(), TIMEOUT)
    assert (error.code, error.range.start.line) == ("E102", 4)
    assert error.message.startswith("unknown name `nowhere`")
    close_document(client, uri)
