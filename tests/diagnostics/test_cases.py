"""The data-driven diagnostic cases: every ``cases/*.yaml`` run through the whole front end.

A ``fails`` case must produce diagnostics with the file's code at exactly the
``expect`` positions (in order); a ``passes`` case must not produce the code at
all, and for a warning code the mission must also validate (no error at all),
so a passing lint case is a legal mission. Each case is loaded from a
temporary directory that is the current directory, so ``"3:7"`` means
``main.mission:3:7`` and included files are named as written. An optional
``limits`` mapping lowers limits of :mod:`uavdsl.limits` for that case (so a
limit can be tested with a small file).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from uavdsl import limits
from uavdsl.checks.catalogue import MISSION_STAGE_MODULES, catalogue, stage_rules
from uavdsl.checks.files import check_file

CASES = Path(__file__).parent / "cases"
PACKAGE = Path(__file__).resolve().parents[2] / "uavdsl"
MAIN = "main.mission"


def _case_files() -> list[Path]:
    return sorted(CASES.glob("*.yaml"))


def _cases() -> list[pytest.param]:
    params = []
    for path in _case_files():
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        for kind in ("fails", "passes"):
            for case in doc.get(kind) or ():
                params.append(
                    pytest.param(doc["code"], kind, case, id=f"{path.stem}-{kind}-{case['name']}")
                )
    return params


def _write(tmp: Path, case: dict) -> None:
    if "bytes_hex" in case:
        (tmp / MAIN).write_bytes(bytes.fromhex(case["bytes_hex"]))
    elif "files" in case:
        for name, content in case["files"].items():
            target = tmp / name
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(content, encoding="utf-8")
    else:
        (tmp / MAIN).write_text(case["mission"], encoding="utf-8")


def _position(d) -> str:
    where = f"{d.span.line}:{d.span.column}"
    return where if d.span.file == MAIN else f"{d.span.file}:{where}"


@pytest.mark.parametrize(("code", "kind", "case"), _cases())
def test_case(code: str, kind: str, case: dict, tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    for name, value in (case.get("limits") or {}).items():
        assert hasattr(limits, name), name
        monkeypatch.setattr(limits, name, value)
    _write(tmp_path, case)
    report = check_file(MAIN, lint=True)
    found = [_position(d) for d in report.diagnostics if d.code == code]
    if kind == "fails":
        assert found == case["expect"], [
            f"{_position(d)} {d.code} {d.message}" for d in report.diagnostics
        ]
    else:
        assert found == []
        if code.startswith("W"):
            errors = [
                f"{_position(d)} {d.code} {d.message}" for d in report.diagnostics if d.is_error
            ]
            assert errors == []


def _mission_codes() -> list[str]:
    return sorted(r.code for rules in stage_rules(MISSION_STAGE_MODULES).values() for r in rules)


def test_every_mission_code_has_failing_and_passing_cases() -> None:
    missing = []
    for code in _mission_codes():
        path = CASES / f"{code}.yaml"
        if not path.exists():
            missing.append(f"{code}: no case file")
            continue
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        if doc.get("code") != code:
            missing.append(f"{code}: the file says code {doc.get('code')}")
        if not doc.get("fails"):
            missing.append(f"{code}: no failing case")
        if not doc.get("passes"):
            missing.append(f"{code}: no passing case")
    assert missing == []


def test_every_case_file_is_for_a_mission_code() -> None:
    assert [p.stem for p in _case_files() if p.stem not in _mission_codes()] == []


_CODE_LITERAL = re.compile(r"""["']([EW]\d{3})["']""")


def test_every_code_in_the_code_base_is_in_the_catalogue() -> None:
    used = {
        (code, str(path.relative_to(PACKAGE)))
        for path in PACKAGE.rglob("*.py")
        for code in _CODE_LITERAL.findall(path.read_text(encoding="utf-8"))
    }
    assert sorted(u for u in used if u[0] not in catalogue()) == []
