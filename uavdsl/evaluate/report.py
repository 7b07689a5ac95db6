"""``uavdsl report``: the summary as tables and plots, with the paper's claim side by side.

:func:`write_report` writes one self-contained HTML page (plots embedded as
``data:`` URIs) or a Markdown page with its PNG plots beside it
(``report.md`` -> ``report-length.png``, ...). The same rows give the same
bytes: matplotlib draws with the Agg backend, PNG metadata (software, date)
is left out, and every table and plot is built in a fixed order.

The paper's claim (Balduccini, Regli, Nguyen 2014): network-aware reasoning
shortened missions by up to 30% and cut total staleness by 50% to 100%
against approaches that ignore the network. It is drawn as a shaded band next
to the measured change (with its 95% interval) of ``aware`` against both
baselines.
"""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from uavdsl.evaluate.summary import (
    BASELINES,
    Arm,
    Summary,
    arm_of,
    changes_table,
    plans_table,
    run_notes,
    summarize,
    summary_table,
)

__all__ = ["CLAIM", "ReportError", "write_report", "render_report"]

CLAIM = {"length": (-0.30, 0.0), "staleness": (-1.00, -0.50)}
"""The paper's claimed change of ``aware`` against network-unaware approaches."""


class ReportError(Exception):
    """The report cannot be written."""


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    plt.rcParams.update(
        {"svg.hashsalt": "uavdsl", "figure.dpi": 100, "font.size": 9, "axes.grid": False}
    )
    return plt


def _png(fig: Any) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None}, bbox_inches="tight")
    import matplotlib.pyplot as plt

    plt.close(fig)
    return buf.getvalue()


def _arms(rows: Sequence[Mapping[str, Any]]) -> list[Arm]:
    return sorted({arm_of(r) for r in rows}, key=Arm.sort_key)


def _distribution(rows: Sequence[Mapping[str, Any]], metric: str) -> bytes:
    plt = _pyplot()
    arms = _arms(rows)
    data = [[r[metric] for r in rows if arm_of(r) == a and r["success"]] for a in arms]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    positions = [i + 1 for i, d in enumerate(data) if d]
    if positions:
        ax.boxplot([d for d in data if d], positions=positions, widths=0.6, showmeans=True)
    ax.set_xticks(range(1, len(arms) + 1))
    ax.set_xticklabels([a.label for a in arms], rotation=20, ha="right")
    ax.set_xlim(0.4, len(arms) + 0.6)
    ax.set_ylabel(f"real {metric} (successful runs)")
    ax.set_title(f"Mission {metric} per arm (box: quartiles, triangle: mean)")
    return _png(fig)


def _success(summary: Summary) -> bytes:
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 2.8))
    labels = [a.arm.label for a in summary.arms]
    rates = [100 * a.success_rate for a in summary.arms]
    ax.bar(range(len(labels)), rates, color="#4c72b0")
    for i, r in enumerate(rates):
        ax.text(i, r + 1, f"{r:.0f}%", ha="center", va="bottom")
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, rotation=20, ha="right")
    ax.set_ylim(0, 112)
    ax.set_ylabel("success rate (%)")
    ax.set_title("Runs in which the base got every picture by the horizon")
    return _png(fig)


def _claim(summary: Summary) -> bytes | None:
    aware = next((a for a in summary.arms if a.arm == Arm("aware", True)), None)
    if aware is None:
        return None
    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(7, 2.6), sharey=True)
    for ax, metric in zip(axes, ("length", "staleness"), strict=True):
        low, high = CLAIM[metric]
        ax.axvspan(100 * low, 100 * high, color="#f2c14e", alpha=0.5, label="paper's claim")
        ax.axvline(0, color="grey", lw=0.8)
        names = []
        for y, name in enumerate(BASELINES):
            change = next(
                (c for c in aware.changes if c.baseline == name and c.metric == metric), None
            )
            names.append(f"vs {BASELINES[name].label}")
            if change is None or change.change is None:
                continue
            x = 100 * change.change
            if change.low is not None and change.high is not None:
                err = [[x - 100 * change.low], [100 * change.high - x]]
                ax.errorbar(x, y, xerr=err, fmt="o", color="#c44e52", capsize=4)
            else:
                ax.plot(x, y, "o", color="#c44e52")
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(names)
        ax.set_ylim(-0.7, len(names) - 0.3)
        ax.set_xlim(-105, 40)
        ax.set_xlabel(f"change of mean {metric} (%)")
        ax.set_title(f"aware: {metric}")
    axes[0].legend(loc="lower left", fontsize=7)
    return _png(fig)


def _groups(rows: Sequence[Mapping[str, Any]]) -> list[tuple[str, list[Mapping[str, Any]]]]:
    """All runs, then (when both occur) the missions without and with scripted failures."""
    groups = [("all runs", list(rows))]
    without = [r for r in rows if not r.get("scripted_events")]
    with_ = [r for r in rows if r.get("scripted_events")]
    if without and with_:
        groups += [("missions without scripted failures", without)]
        groups += [("missions with scripted failures", with_)]
    return groups


def _claim_text(summary: Summary) -> list[str]:
    aware = next((a for a in summary.arms if a.arm == Arm("aware", True)), None)
    if aware is None:
        return ["No `aware` runs with replanning agents: the claim cannot be compared."]
    lines = []
    for c in aware.changes:
        low, high = CLAIM[c.metric]
        if c.change is None:
            verdict = "cannot be computed"
        elif c.low is not None and c.high is not None and low <= c.low and c.high <= high:
            verdict = "inside the claimed range"
        elif c.low is not None and c.high is not None and (c.high < low or c.low > high):
            verdict = "outside the claimed range"
        else:
            verdict = "overlaps the claimed range"
        lines.append(
            f"{c.metric} of aware vs {BASELINES[c.baseline].label}: {c.text()}; claimed "
            f"{100 * low:+.0f}% to {100 * high:+.0f}%: {verdict}"
        )
    return lines


def _md_table(table: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(table[0]) + " |", "|" + "---|" * len(table[0])]
    lines += ["| " + " | ".join(r) + " |" for r in table[1:]]
    return "\n".join(lines)


def _html_table(table: Sequence[Sequence[str]]) -> str:
    head = "".join(f"<th>{html.escape(c)}</th>" for c in table[0])
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in table[1:]
    )
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def render_report(
    rows: Sequence[Mapping[str, Any]], fmt: str, *, source: str, stem: str = "report"
) -> tuple[str, dict[str, bytes]]:
    """The page (``html`` or ``md``) and, for Markdown, the PNG files it links to."""
    overall = summarize(rows)
    images: list[tuple[str, str, bytes]] = [
        ("length", "Mission length per arm", _distribution(rows, "length")),
        ("staleness", "Total staleness per arm", _distribution(rows, "staleness")),
        ("success", "Success rate per arm", _success(overall)),
    ]
    claim = _claim(overall)
    if claim is not None:
        images.append(("claim", "The paper's claim next to the measured change", claim))
    files: dict[str, bytes] = {}
    parts: list[tuple[str, Any]] = []  # ("h2", text), ("p", text), ("table", t), ("img", ...)
    parts.append(
        ("p", "; ".join([f"{overall.runs} runs from {source}", *run_notes(overall)]) + ".")
    )
    parts.append(("p", overall.rule))
    parts.append(("h2", "The paper's claim"))
    parts.extend(("li", line) for line in _claim_text(overall))
    for title, group in _groups(rows):
        s = overall if title == "all runs" else summarize(group)
        parts.append(("h2", f"Summary: {title}"))
        parts.append(("table", summary_table(s)))
        parts.append(("p", "Change of the mean against the baselines (95% CI; n pairs):"))
        parts.append(("table", changes_table(s)))
        if s.plans:
            parts.append(
                ("p", "What the plans predict (one pair per mission), against the unaware plan:")
            )
            parts.append(("table", plans_table(s)))
    parts.append(("h2", "Plots"))
    for name, caption, png in images:
        parts.append(("img", (name, caption, png)))
    title = "uavdsl evaluation report"
    if fmt == "md":
        out = [f"# {title}", ""]
        for kind, value in parts:
            if kind == "h2":
                out += [f"## {value}", ""]
            elif kind == "p":
                out += [value, ""]
            elif kind == "li":
                out += [f"- {value}"]
            elif kind == "table":
                out += ["", _md_table(value), ""]
            else:
                name, caption, png = value
                filename = f"{stem}-{name}.png"
                files[filename] = png
                out += [f"![{caption}]({filename})", ""]
        return "\n".join(out).rstrip("\n") + "\n", files
    body = [f"<h1>{title}</h1>"]
    in_list = False
    for kind, value in parts:
        if kind == "li" and not in_list:
            body.append("<ul>")
            in_list = True
        elif kind != "li" and in_list:
            body.append("</ul>")
            in_list = False
        if kind == "h2":
            body.append(f"<h2>{html.escape(value)}</h2>")
        elif kind == "p":
            body.append(f"<p>{html.escape(value)}</p>")
        elif kind == "li":
            body.append(f"<li>{html.escape(value)}</li>")
        elif kind == "table":
            body.append(_html_table(value))
        else:
            name, caption, png = value
            data = base64.b64encode(png).decode("ascii")
            body.append(
                f'<figure><img alt="{html.escape(caption)}" src="data:image/png;base64,{data}">'
                f"<figcaption>{html.escape(caption)}</figcaption></figure>"
            )
    if in_list:
        body.append("</ul>")
    style = (
        "body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em}"
        "table{border-collapse:collapse;margin:0.5em 0}"
        "td,th{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left}"
        "img{max-width:100%}"
    )
    page = (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{title}</title><style>{style}</style></head><body>\n"
        + "\n".join(body)
        + "\n</body></html>\n"
    )
    return page, files


def write_report(rows: Sequence[Mapping[str, Any]], output: Path, *, source: str) -> list[Path]:
    """Write the report (``.html`` or ``.md``) and its images; the paths written."""
    fmt = "html" if output.suffix.lower() == ".html" else "md"
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise ReportError(
            "the report's plots need matplotlib: pip install 'uavdsl[eval]'"
        ) from None
    page, files = render_report(rows, fmt, source=source, stem=output.stem)
    written = []
    try:
        output.parent.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            path = output.with_name(name)
            path.write_bytes(data)
            written.append(path)
        output.write_text(page, encoding="utf-8")
    except OSError as exc:
        raise ReportError(f"{output}: cannot write the report: {exc}") from None
    written.append(output)
    return written
