"""The checks of the network statements (docs/network.md) -> :class:`~uavdsl.model.NetworkSettings`.

Called by the resolver (:mod:`uavdsl.checks.resolve`) once names are declared.
Errors use the resolver's codes where the problem is the same (E102 unknown
name, E206 repeated statement, E301 a number that must be positive, E501 a step
outside the horizon, E601 a limit) and the E7xx codes of
:mod:`uavdsl.checks.codes` for what only the network has.

Defaults are the ideal network: unlimited bandwidth, no loss, pictures of one
message, the mission-aware priority, no background traffic.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from uavdsl import limits
from uavdsl.checks.once import first_of_each
from uavdsl.diagnostics import Diagnostic, Severity, Span
from uavdsl.grammar.ast import (
    NETWORK_STATEMENTS,
    BandwidthDecl,
    LossDecl,
    Name,
    Number,
    Percent,
    PictureSizeDecl,
    PriorityDecl,
    Statement,
    TrafficDecl,
)
from uavdsl.model import Flow, Mission, NetworkSettings, squared_distance

__all__ = ["DISCIPLINES", "check_network", "network_lint"]

DISCIPLINES = ("mission", "fifo")
"""The queue disciplines of ``network priority`` (docs/network.md)."""


class _Reporter(Protocol):
    """What the checks need from the resolver's checker."""

    decls: dict

    def error(
        self, code: str, message: str, span: Span, help: str | None = None, notes: tuple = ()
    ) -> None: ...

    def _positive(self, num: Number, what: str, maximum: int | None, limit_name: str) -> bool: ...

    def _unknown(self, name: Name) -> None: ...


_KEYS = {
    BandwidthDecl: ("bandwidth", "`network bandwidth`"),
    LossDecl: ("loss", "`network loss`"),
    PriorityDecl: ("priority", "`network priority`"),
    PictureSizeDecl: ("picture", "`picture size`"),
}


def check_network(
    checker: _Reporter, statements: Sequence[Statement], horizon: int | None
) -> NetworkSettings:
    """The network settings of ``statements``; problems are reported on ``checker``.

    The result is meaningful only when no error was reported.
    """
    mine = [s for s in statements if isinstance(s, NETWORK_STATEMENTS)]
    if not mine:
        return NetworkSettings()
    first = first_of_each(checker, mine, lambda s: _KEYS.get(type(s)))  # flows may repeat
    settings: dict = {"declared": True, "spans": {k: s.span for k, s in first.items()}}
    band = first.get("bandwidth")
    what = "the bandwidth"
    if isinstance(band, BandwidthDecl) and checker._positive(
        band.value, what, limits.MAX_BANDWIDTH, "MAX_BANDWIDTH"
    ):
        settings["bandwidth"] = band.value.value
    size = first.get("picture")
    if isinstance(size, PictureSizeDecl):
        what = "the picture size"
        if checker._positive(size.value, what, limits.MAX_PICTURE_SIZE, "MAX_PICTURE_SIZE"):
            settings["picture_size"] = size.value.value
    loss = first.get("loss")
    if isinstance(loss, LossDecl):
        near, far = _percent(checker, loss.near), _percent(checker, loss.far)
        if near is not None and far is not None:
            if far < near:
                checker.error(
                    "E702",
                    f"the loss decreases with distance: {_show(near)}% at distance 0, "
                    f"{_show(far)}% at the radio range",
                    loss.span,
                    help=f"write `network loss {_show(far)}% to {_show(near)}%`, or the same "
                    "percentage twice for a loss that does not depend on distance",
                )
            settings["loss_near"], settings["loss_far"] = near, far
    prio = first.get("priority")
    if isinstance(prio, PriorityDecl):
        word = prio.discipline.value
        if word in DISCIPLINES:
            settings["priority"] = word
        else:
            checker.error(
                "E703",
                f"unknown network priority `{word}`",
                prio.discipline.span,
                help="the priorities are `mission` (pictures first) and `fifo` (arrival order)",
            )
    settings["flows"] = _flows(checker, [s for s in mine if isinstance(s, TrafficDecl)], horizon)
    return NetworkSettings(**settings)


def _show(value: float) -> str:
    return f"{value:g}"


def _percent(checker: _Reporter, p: Percent) -> float | None:
    """The value of a percentage, or ``None`` after reporting E701."""
    if p.spaced:
        checker.error(
            "E701",
            "a percentage is written without spaces",
            p.span,
            help="write it as `5%` or `2.5%`",
        )
        return None
    if p.value < 0 or p.value > 100:
        shown = p.number.text
        checker.error(
            "E701",
            f"the percentage {shown}% is outside 0..100",
            p.span,
            help="a loss is a probability: between 0% and 100%",
        )
        return None
    return p.value


def _flows(
    checker: _Reporter, decls: Sequence[TrafficDecl], horizon: int | None
) -> tuple[Flow, ...]:
    if len(decls) > limits.MAX_FLOWS:
        checker.error(
            "E601",
            f"more than {limits.MAX_FLOWS} `traffic` statements (MAX_FLOWS)",
            decls[limits.MAX_FLOWS].span,
        )
        return ()
    flows: list[Flow] = []
    for d in decls:
        ok = all([_endpoint(checker, d.source), _endpoint(checker, d.destination)])
        if ok and d.source.value == d.destination.value:
            checker.error(
                "E705",
                f"a flow from `{d.source.value}` to itself",
                d.span,
                help="background traffic goes from one radio node to another",
            )
            ok = False
        rate_ok = checker._positive(
            d.rate, "a flow's rate", limits.MAX_TRAFFIC_RATE, "MAX_TRAFFIC_RATE"
        )
        start, end = 0, None
        if d.start is not None and d.end is not None:
            start, end = d.start.value, d.end.value
            for n in (d.start, d.end):
                if n.value < 0 or (horizon is not None and n.value > horizon):
                    upto = f"0..{horizon}" if horizon is not None else "0 or more"
                    checker.error(
                        "E501", f"flow step {n.value} is outside the steps {upto}", n.span
                    )
                    ok = False
            if end < start:
                checker.error(
                    "E706",
                    f"the flow's interval ends (step {end}) before it starts (step {start})",
                    d.end.span,
                    help=f"write `from step {end} to step {start}`",
                )
                ok = False
        if ok and rate_ok:
            flows.append(
                Flow(d.source.value, d.destination.value, d.rate.value, start, end, d.span)
            )
    return tuple(flows)


def _endpoint(checker: _Reporter, name: Name) -> bool:
    d = checker.decls.get(name.value)
    if d is None:
        checker._unknown(name)
        return False
    if d.kind not in ("base", "relay", "uav"):
        checker.error(
            "E704",
            f"a flow needs radio nodes (the base, relays, UAVs), but `{name.value}` is a {d.kind}",
            name.span,
        )
        return False
    return True


# -- lint: W201, W202 ------------------------------------------------------------------


def network_lint(mission: Mission) -> list[Diagnostic]:
    """Warnings about network settings that are legal but probably not what was meant."""
    net = mission.network
    found: list[Diagnostic] = []
    if net.loss_near >= 100:
        found.append(
            Diagnostic(
                "W202",
                "every message over every link is lost: no picture can reach the base",
                _loss_span(mission),
                Severity.WARNING,
                "lower the loss at distance 0, e.g. `network loss 5% to 100%`",
            )
        )
    if net.priority == "fifo" and net.bandwidth is not None and net.flows:
        found += _saturated_base(mission, net.bandwidth)
    return found


def _loss_span(mission: Mission) -> Span:
    return mission.network.spans.get("loss") or Span.point(mission.source)


def _saturated_base(mission: Mission, bandwidth: int) -> list[Diagnostic]:
    """W201: every node that can link to the base sends it more background than a link carries."""
    r2 = mission.radio_range * mission.radio_range
    here = mission.position[mission.base]
    neighbours = [
        *(r for r in mission.relays if squared_distance(mission.position[r], here) <= r2),
        *mission.uavs,
    ]
    found: list[Diagnostic] = []
    for inbound in (True, False):
        sent: dict[str, int] = {}
        first: dict[str, Flow] = {}
        for f in mission.network.flows:
            if f.start != 0 or f.end is not None:
                continue
            peer, base = (f.source, f.destination) if inbound else (f.destination, f.source)
            if base != mission.base:
                continue
            sent[peer] = sent.get(peer, 0) + f.rate
            first.setdefault(peer, f)
        if all(sent.get(n, 0) > bandwidth for n in neighbours):
            flows = [first[n] for n in neighbours]
            way = "into" if inbound else "out of"
            span = flows[0].span or Span.point(mission.source)
            found.append(
                Diagnostic(
                    "W201",
                    f"background traffic saturates every link {way} the base "
                    f"(bandwidth {bandwidth}): under `fifo` no picture can get through",
                    span,
                    Severity.WARNING,
                    "use `network priority mission`, lower the rates or raise the bandwidth",
                    tuple(
                        (f"`{f.source} -> {f.destination}` also saturates its link", f.span)
                        for f in flows[1:]
                        if f.span is not None
                    ),
                )
            )
    return found
