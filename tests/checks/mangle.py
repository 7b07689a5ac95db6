"""Line-level mutations of valid missions, as an editing person might break them.

Shared by the robustness tests of the checks (``test_checks_robust.py``) and of
the CLI (``tests/cli/test_never_traceback.py``): lines deleted, duplicated or
swapped; a number made zero, negative, huge (past ``MAX_INT_DIGITS`` too) or one
off a documented limit; a word replaced by another name, a keyword, a word past
``MAX_NAME_LENGTH`` or nothing.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from hypothesis import strategies as st

from uavdsl import limits
from uavdsl.grammar.syntax import KEYWORDS

__all__ = ["mangled", "NUMBERS", "WORDS"]

_NUMBER = re.compile(r"-?\d+")
_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")

NUMBERS = st.one_of(
    st.sampled_from(["0", "-0", "-1", "1", "3", "7", "50", "51"]),
    st.integers(1, 40).map(lambda k: str(10**k)),
    st.integers(1, 40).map(lambda k: str(-(10**k))),
    st.sampled_from(
        [
            str(bound + delta)
            for bound in (
                limits.MAX_ABS_COORDINATE,
                -limits.MAX_ABS_COORDINATE,
                limits.MAX_RANGE,
                limits.MAX_HORIZON,
            )
            for delta in (-1, 0, 1)
        ]
    ),
)
WORDS = st.one_of(
    st.sampled_from(sorted(KEYWORDS)),
    st.sampled_from(["hb", "r1", "r5", "t1", "t2", "u1", "u2", "w1", "east", "zz", "length"]),
    st.just("n" * (limits.MAX_NAME_LENGTH + 1)),
    st.just(""),
)


def mangled(texts: Sequence[str]) -> st.SearchStrategy[str]:
    """One of ``texts`` with one to four line-level edits (see the module doc)."""

    @st.composite
    def edit(draw: st.DrawFn) -> str:
        lines = draw(st.sampled_from(texts)).splitlines()
        for _ in range(draw(st.integers(1, 4))):
            if not lines:
                break
            i = draw(st.integers(0, len(lines) - 1))
            operation = draw(st.sampled_from(["delete", "duplicate", "swap", "number", "name"]))
            if operation == "delete":
                del lines[i]
            elif operation == "duplicate":
                lines.insert(draw(st.integers(0, len(lines))), lines[i])
            elif operation == "swap":
                j = draw(st.integers(0, len(lines) - 1))
                lines[i], lines[j] = lines[j], lines[i]
            else:
                pattern, values = (_NUMBER, NUMBERS) if operation == "number" else (_WORD, WORDS)
                found = list(pattern.finditer(lines[i]))
                if found:
                    m = found[draw(st.integers(0, len(found) - 1))]
                    lines[i] = lines[i][: m.start()] + draw(values) + lines[i][m.end() :]
        return "\n".join(lines) + "\n"

    return edit()
