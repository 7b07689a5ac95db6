"""The unreliable network in the words of ``uavdsl simulate``'s text report.

Two pieces of the narrative: one line per step on what the network did (when
it did anything worth saying), and the run's counters at the end
(docs/network.md). Both only format the data of :mod:`uavdsl.runtime.radio.trace`.
"""

from __future__ import annotations

from uavdsl.runtime.radio.trace import KindCounters, NetworkStep, NetworkSummary

__all__ = ["network_step_lines", "network_summary_lines"]


def _queues(step: NetworkStep) -> str:
    busy = sorted(step.queues.items(), key=lambda kv: (-kv[1], kv[0]))[:4]
    return ", ".join(f"{n} {q}" for n, q in busy)


def network_step_lines(step: NetworkStep | None) -> list[str]:
    """What the network did at one step: messages sent and lost, drops, the busiest queues."""
    if step is None:
        return []
    p, b = step.pictures, step.background
    if not (p.sent or b.sent or b.dropped or step.queues):
        return []
    parts = []
    if p.sent:
        noun = "message" if p.sent == 1 else "messages"
        parts.append(f"{p.sent} picture {noun} sent" + (f", {p.lost} lost" if p.lost else ""))
    if b.sent:
        parts.append(f"{b.sent} background sent" + (f", {b.lost} lost" if b.lost else ""))
    if b.dropped:
        parts.append(f"{b.dropped} background dropped (ends not in contact)")
    if step.queues:
        parts.append(f"queues {_queues(step)}")
    return ["  network: " + "; ".join(parts)]


def _kind(label: str, k: KindCounters, dropped: bool) -> str:
    text = f"  {label} offered {k.offered}, sent {k.sent}, lost {k.lost}, delivered {k.delivered}"
    return text + (f", dropped {k.dropped}" if dropped else "")


def network_summary_lines(summary: NetworkSummary | None) -> list[str]:
    """The run's network counters, or nothing on the ideal network."""
    if summary is None:
        return []
    s = summary.settings
    band = "unlimited" if s["bandwidth"] is None else str(s["bandwidth"])
    near, far = s["loss"]
    flows = s["flows"]
    lines = [
        f"network (unreliable): bandwidth {band}, loss {near:g}% to {far:g}%, "
        f"picture size {s['picture_size']}, priority {s['priority']}, "
        f"{flows} background flow{'' if flows == 1 else 's'}",
        _kind("picture messages:   ", summary.pictures, False),
        _kind("background messages:", summary.background, True),
    ]
    if summary.max_queue:
        lines.append(
            f"  largest queue: {summary.max_queue} "
            f"message{'' if summary.max_queue == 1 else 's'} at {summary.max_queue_node} "
            f"(step {summary.max_queue_step})"
        )
    else:
        lines.append("  largest queue: 0 (nothing ever waited)")
    return lines
