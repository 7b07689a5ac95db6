"""The diagnostic codes of stage 1 (reading, parsing, including): E0xx.

E001-E007 are about the bytes and tokens of a file, E010-E019 about syntax,
E020-E025 about includes. The catalogue (:mod:`uavdsl.checks.catalogue`)
collects :data:`RULES` with the other stages' rules; ``docs/diagnostics.md``
and the SARIF rules are generated from it.
"""

from __future__ import annotations

from uavdsl.diagnostics import Rule

__all__ = ["RULES", "VALID_MISSION"]

VALID_MISSION = """\
mission m
radio range 7
move range 3
base hb at (0, 0)
target t1 at (3, 0)
uav u1 at hb
"""
"""The smallest complete mission; the good examples below build on it."""


def _with(*lines: str) -> str:
    return VALID_MISSION + "".join(line + "\n" for line in lines)


RULES: tuple[Rule, ...] = (
    Rule(
        "E001",
        "not-utf8",
        "The file is not valid UTF-8 text.",
        bad="mission caf\\xe9   # the file was saved as Latin-1: byte 0xe9",
        good="mission cafe",
        explanation="Mission files are UTF-8 (docs/language.md). The diagnostic points at the "
        "line and column of the first byte that is not part of a UTF-8 character. "
        "A UTF-8 byte order mark at the start of the file is accepted.",
    ),
    Rule(
        "E002",
        "binary-file",
        "The file is binary, not text.",
        bad="(a file containing a NUL byte, or mostly control characters)",
        good=VALID_MISSION,
        explanation="A NUL byte anywhere, or more than 10% of control characters "
        "(other than tab, newline, carriage return and form feed) in the first "
        "8 KiB, marks a binary file; it is not parsed at all.",
    ),
    Rule(
        "E003",
        "empty-file",
        "The mission file has no statements.",
        bad="# only a comment\n",
        good=VALID_MISSION,
        explanation="A root mission file that is empty, blank, or only comments is "
        "almost certainly the wrong file. Included files may be empty.",
    ),
    Rule(
        "E004",
        "file-too-large",
        "The file is larger than the limit and was not read.",
        bad="(a mission file of more than 8 MiB)",
        good=VALID_MISSION,
        explanation="Files larger than `MAX_FILE_BYTES` are refused from their size, "
        "before any of them is read; so is an include that would bring the mission's "
        "files together beyond `MAX_TOTAL_BYTES`.",
    ),
    Rule(
        "E005",
        "number-too-long",
        "An integer literal has more digits than the limit.",
        bad=_with("horizon 1000000000000000000000"),
        good=_with("horizon 40"),
        explanation="Integers longer than `MAX_INT_DIGITS` digits are refused before "
        "conversion, so a huge literal cannot cost time or memory.",
    ),
    Rule(
        "E006",
        "name-too-long",
        "A name is longer than the limit.",
        bad=_with("relay " + "r" * 70 + " at (0, 6)"),
        good=_with("relay r1 at (0, 6)"),
        explanation="Names are limited to `MAX_NAME_LENGTH` characters.",
    ),
    Rule(
        "E007",
        "control-character",
        "The file contains a control character that mission text may not contain.",
        bad=VALID_MISSION.replace("mission m", 'mission m "the \x1b[31mred\x1b[0m team"'),
        good=VALID_MISSION.replace("mission m", 'mission m "the red team"'),
        explanation="Mission text may contain tabs, newlines and carriage returns, and form "
        "feeds between tokens; no other C0 control character, no DEL, no C1 control, "
        "neither U+FFFE nor U+FFFF, and no bidirectional override or isolate "
        "(U+202A-U+202E, U+2066-U+2069). They would reach terminal output as escape "
        "sequences, make SVG ill-formed, or make a line read differently from how it "
        "parses. The diagnostic points at the first one.",
    ),
    Rule(
        "E010",
        "syntax-error",
        "The statement does not follow the syntax of the language.",
        bad=_with("link w1 (3, 0)"),
        good=_with("link hb -- (3, 0)"),
        explanation="The general syntax error: the message says what was expected and "
        "what was found, and the help line shows the statement's shape.",
    ),
    Rule(
        "E011",
        "unknown-statement",
        "A line starts with a word that is not a statement keyword.",
        bad=_with("reley r1 at (0, 6)"),
        good=_with("relay r1 at (0, 6)"),
        explanation="Every statement starts with a keyword (`mission`, `base`, `relay`, "
        "`uav`, `at`, ...). The closest keyword is suggested.",
    ),
    Rule(
        "E012",
        "missing-comma",
        "A comma is missing in a coordinate or a list.",
        bad=_with("relay r1 at (0 6)"),
        good=_with("relay r1 at (0, 6)"),
        explanation="Coordinates are written `(X, Y)` and lists (event subjects, "
        "objectives) are separated by commas.",
    ),
    Rule(
        "E013",
        "missing-at",
        "`at` is missing between a declared name and its place.",
        bad=_with("relay r1 (0, 6)"),
        good=_with("relay r1 at (0, 6)"),
        explanation="Objects and UAVs are declared as `KIND NAME at PLACE`.",
    ),
    Rule(
        "E014",
        "unclosed-parenthesis",
        "A `(` is never closed.",
        bad=_with("relay r1 at (0, 6", "relay r2 at (6, 0)"),
        good=_with("relay r1 at (0, 6)", "relay r2 at (6, 0)"),
        explanation="Inside parentheses a statement continues on the next line, so a "
        "missing `)` shows up later; the diagnostic is reported where the parser "
        "noticed it, with a note pointing at the opening parenthesis.",
    ),
    Rule(
        "E015",
        "keyword-as-name",
        "A keyword is used where a name is expected.",
        bad=_with("relay relay at (0, 6)"),
        good=_with("relay relay_1 at (0, 6)"),
        explanation="Keywords are not names; `docs/language.md` lists them.",
    ),
    Rule(
        "E016",
        "bad-event",
        "An event line is not of the form `at step N: ACTION`.",
        bad=_with("at step 6 fail r1", "relay r1 at (0, 6)"),
        good=_with("relay r1 at (0, 6)", "at step 6: fail r1"),
        explanation="Covers a missing `step`, step number or colon, an unknown action "
        "word (the closest one is suggested) and a `divert` without `to`.",
    ),
    Rule(
        "E017",
        "misplaced-description",
        "A description string is not directly after the `mission` line.",
        bad='mission m\nradio range 7\n"A small mission"\n',
        good='mission m\n"A small mission"\nradio range 7\n',
        explanation="The optional description belongs to the mission: it is written on "
        "the `mission` line or on the statement line right after it, once.",
    ),
    Rule(
        "E018",
        "unexpected-character",
        "A character that cannot appear in a mission file.",
        bad=_with("radio range = 7"),
        good=VALID_MISSION,
        explanation="Names use ASCII letters, digits and `_`; the only punctuation is "
        "`( ) , : --` and `#` for comments.",
    ),
    Rule(
        "E019",
        "unterminated-string",
        "A string has no closing quote on its line.",
        bad='mission m\n"A small mission\n',
        good='mission m\n"A small mission"\n',
        explanation='Strings (descriptions and include paths) end on their line with `"`.',
    ),
    Rule(
        "E020",
        "include-not-found",
        "An included file does not exist.",
        bad=_with('include "missing.mission"'),
        good=VALID_MISSION,
        explanation="Include paths are relative to the directory of the including file.",
    ),
    Rule(
        "E021",
        "include-cycle",
        "Files include each other in a cycle.",
        bad='# main.mission\ninclude "other.mission"\n# other.mission\ninclude "main.mission"\n',
        good='# main.mission\ninclude "other.mission"\n# other.mission: no include back\n',
        explanation="Reported at the include that closes the cycle, with the chain of files.",
    ),
    Rule(
        "E022",
        "include-outside-project",
        "An include path is absolute or leads outside the root file's directory.",
        bad=_with('include "/etc/passwd"'),
        good=_with('include "events.mission"'),
        explanation="After resolving symbolic links, every included file must be inside "
        "the directory tree of the root mission file, so a mission cannot read "
        "arbitrary files.",
    ),
    Rule(
        "E023",
        "include-too-deep",
        "Includes are nested too deeply, or too many files are included.",
        bad="(a chain of more than 16 nested includes)",
        good="(a flatter include structure)",
        explanation="Limits: `MAX_INCLUDE_DEPTH` nested includes and `MAX_INCLUDED_FILES` "
        "included files per mission; once the files read hold more than "
        "`MAX_STATEMENTS` statements, no further include is read.",
    ),
    Rule(
        "E024",
        "unreadable-file",
        "A mission file cannot be read (missing, a directory, no permission).",
        bad="uavdsl validate no-such-file.mission",
        good="uavdsl validate missions/relay_failure.mission",
        explanation="Used for the root file and for included files that exist but cannot "
        "be read (a missing included file is E020).",
    ),
    Rule(
        "E025",
        "include-not-mission",
        "An included file does not have the `.mission` extension.",
        bad=_with('include "events.txt"'),
        good=_with('include "events.mission"'),
        explanation="Only `.mission` files can be included.",
    ),
)
