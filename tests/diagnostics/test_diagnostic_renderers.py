"""The renderers: the same diagnostics in text, JSON, GitHub annotations and SARIF."""

from __future__ import annotations

import json

from uavdsl.checks import formats
from uavdsl.checks.catalogue import catalogue
from uavdsl.diagnostics import Diagnostic, Severity, Span

SOURCE = "mission m\nrelay t1 at (0, 3)\n\tuav u1 at bh\ntarget 目標 at (1, 1)\n"
SOURCES = {"m.mission": SOURCE}

DUPLICATE = Diagnostic(
    "E101",
    "`t1` is already declared (as a target)",
    Span("m.mission", 2, 7, 2, 9),
    help="rename one of them",
    notes=(("`t1` first declared here", Span("m.mission", 4, 8, 4, 10)),),
)
UNKNOWN = Diagnostic("E102", "unknown name `bh`", Span("m.mission", 3, 12, 3, 14))
AT_END = Diagnostic("E203", "the mission has no target", Span.point("m.mission", 1, 10))
WARNING = Diagnostic(
    "W101",
    "no UAV can reach target `t9`, 100%: a, b",
    Span("m.mission", 1, 1, 1, 8),
    Severity.WARNING,
)


def test_text_shows_the_line_with_carets_help_and_notes() -> None:
    assert formats.text([DUPLICATE], SOURCES) == (
        "m.mission:2:7: E101 `t1` is already declared (as a target)\n"
        "  |\n"
        "2 | relay t1 at (0, 3)\n"
        "  |       ^^\n"
        "  = help: rename one of them\n"
        "  = note: `t1` first declared here: m.mission:4:8\n"
        "  |\n"
        "4 | target 目標 at (1, 1)\n"
        "  |        ^^^^\n"
    )


def test_text_expands_tabs_and_keeps_carets_aligned() -> None:
    out = formats.text([UNKNOWN], SOURCES).splitlines()
    assert out[2] == "3 |     uav u1 at bh"
    assert out[3] == "  |               ^^"


def test_text_puts_one_caret_for_a_zero_width_span_even_past_the_line_end() -> None:
    out = formats.text([AT_END], SOURCES).splitlines()
    assert out[2:] == ["1 | mission m", "  |          ^"]


def test_text_without_sources_is_just_the_header_lines_sorted() -> None:
    assert formats.text([UNKNOWN, AT_END]) == (
        "m.mission:1:10: E203 the mission has no target\n\nm.mission:3:12: E102 unknown name `bh`\n"
    )


def test_text_shows_control_characters_as_replacement_characters() -> None:
    d = Diagnostic("E010", "bad", Span("x.mission", 1, 3, 1, 4))
    out = formats.text([d], {"x.mission": "a\x1b[31mb\n"}).splitlines()
    assert out[2] == "1 | a\N{REPLACEMENT CHARACTER}[31mb"


def test_text_of_nothing_is_empty() -> None:
    assert formats.text([], SOURCES) == ""


def test_json_lists_the_documented_keys() -> None:
    (item,) = json.loads(formats.json([DUPLICATE]))
    assert item == {
        "code": "E101",
        "name": "duplicate-name",
        "severity": "error",
        "message": "`t1` is already declared (as a target)",
        "help": "rename one of them",
        "file": "m.mission",
        "line": 2,
        "column": 7,
        "end_line": 2,
        "end_column": 9,
        "notes": [
            {
                "message": "`t1` first declared here",
                "file": "m.mission",
                "line": 4,
                "column": 8,
                "end_line": 4,
                "end_column": 10,
            }
        ],
    }


def test_github_writes_one_workflow_command_per_diagnostic() -> None:
    out = formats.github([UNKNOWN, WARNING]).splitlines()
    assert out == [
        "::warning file=m.mission,line=1,col=1,endLine=1,endColumn=8,"
        "title=W101 unreachable-target::no UAV can reach target `t9`, 100%25: a, b",
        "::error file=m.mission,line=3,col=12,endLine=3,endColumn=14,"
        "title=E102 unknown-name::unknown name `bh`",
    ]


def test_github_escapes_properties_and_data_by_githubs_rules() -> None:
    d = Diagnostic("E101", "a%b\r\nc", Span("dir,x:y%.mission", 1, 1, 1, 2), help="h: i")
    (line,) = formats.github([d]).splitlines()
    assert line.startswith("::error file=dir%2Cx%3Ay%25.mission,line=1,")
    assert line.endswith("::a%25b%0D%0Ac%0Ahelp: h: i")


def test_sarif_has_the_required_structure() -> None:
    log = json.loads(formats.sarif([DUPLICATE, WARNING, AT_END]))
    assert log["version"] == "2.1.0" and log["$schema"].endswith("sarif-2.1.0.json")
    (run,) = log["runs"]
    driver = run["tool"]["driver"]
    assert {"name", "version", "informationUri", "rules"} <= driver.keys()
    rules = driver["rules"]
    assert [r["id"] for r in rules] == list(catalogue())
    for r in rules:
        assert r["name"] and r["shortDescription"]["text"] and r["fullDescription"]["text"]
        assert r["help"]["text"]
        assert r["defaultConfiguration"]["level"] in ("error", "warning")
    levels = {}
    for result in run["results"]:
        assert rules[result["ruleIndex"]]["id"] == result["ruleId"]
        assert result["message"]["text"]
        (loc,) = result["locations"]
        phys = loc["physicalLocation"]
        assert phys["artifactLocation"]["uri"] == "m.mission"
        region = phys["region"]
        assert region["startLine"] >= 1 and region["startColumn"] >= 1
        assert (region["endLine"], region["endColumn"]) >= (
            region["startLine"],
            region["startColumn"],
        )
        levels[result["ruleId"]] = result["level"]
    assert levels == {"E101": "error", "W101": "warning", "E203": "error"}


def test_sarif_notes_become_related_locations() -> None:
    (result,) = json.loads(formats.sarif([DUPLICATE]))["runs"][0]["results"]
    (related,) = result["relatedLocations"]
    assert related["message"]["text"] == "`t1` first declared here"
    assert related["physicalLocation"]["region"]["startLine"] == 4


def test_sarif_uris_of_absolute_paths_are_file_uris_and_spaces_are_encoded() -> None:
    d = Diagnostic("E102", "x", Span("/tmp/my missions/a.mission", 1, 1, 1, 2))
    e = Diagnostic("E102", "x", Span("my missions/a.mission", 1, 1, 1, 2))
    uris = [
        r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
        for r in json.loads(formats.sarif([d, e]))["runs"][0]["results"]
    ]
    assert uris == ["file:///tmp/my%20missions/a.mission", "my%20missions/a.mission"]


def test_every_renderer_is_deterministic_and_order_independent() -> None:
    diags = [DUPLICATE, UNKNOWN, AT_END, WARNING]
    for fmt, fn in formats.RENDERERS.items():
        assert fn(diags, SOURCES) == fn(list(reversed(diags)), SOURCES), fmt
