"""Simulation traces built in tests, following ``docs/trace-format.md`` line by line.

The replay is tested against traces made here from a mission and per-UAV
paths: the world model supplies links, contact groups and pictures step by
step (with relays going down from a given step), and the test adds the
agents' reports it wants to see in the log. This is not a simulator: the
UAVs follow the given paths whatever happens.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any

from uavdsl.model import Mission, Point
from uavdsl.world.contact import linked_pairs, network_model
from uavdsl.world.metrics import MetricsRecorder, advance, location_at
from uavdsl.world.pictures import no_pictures, target_sites

__all__ = ["build_trace", "trace_text"]


def _pt(p: Point) -> list[int]:
    return [p[0], p[1]]


def build_trace(
    mission: Mission,
    paths: Mapping[str, Sequence[Point]],
    *,
    steps: int,
    failures: Mapping[int, Sequence[str]] | None = None,
    statuses: Mapping[int, Mapping[str, str]] | None = None,
    agents: Mapping[int, Mapping[str, Mapping[str, Any]]] | None = None,
    plan: Mapping[str, Sequence[Point]] | None = None,
    summary: bool = True,
) -> list[dict[str, Any]]:
    """The trace's lines as objects: header, ``steps + 1`` step lines, then the summary.

    ``failures[s]`` are radio nodes that go down at step ``s`` (and stay down);
    ``statuses[s]`` sets UAV statuses from step ``s`` on; ``agents[s]`` is the
    ``agents`` entry of step ``s``.
    """
    failures = failures or {}
    statuses = statuses or {}
    agents = agents or {}
    network = network_model(mission, "aware")
    sites = target_sites(mission)
    holdings = no_pictures(mission)
    recorder = MetricsRecorder(mission)
    header = {
        "format": "uavdsl-trace/1",
        "mission": mission.name,
        "strategy": "aware",
        "seed": 0,
        "horizon": mission.horizon,
        "radio_range": mission.radio_range,
        "move_range": mission.move_range,
        "sensing_range": mission.sensing_range,
        "base": {"name": mission.base, "at": _pt(mission.position[mission.base])},
        "relays": [{"name": r, "at": _pt(mission.position[r])} for r in mission.relays],
        "targets": [{"name": t, "at": _pt(mission.position[t])} for t in mission.targets],
        "locations": [_pt(p) for p in mission.locations],
        "uavs": [{"name": u, "start": _pt(mission.position[u])} for u in mission.uavs],
        "plan": {u: [_pt(p) for p in path] for u, path in (plan or paths).items()},
    }
    lines: list[dict[str, Any]] = [header]
    down: set[str] = set()
    status = {u: "active" for u in mission.uavs}
    for s in range(steps + 1):
        fresh = sorted(failures.get(s, ()))
        down.update(fresh)
        status.update(statuses.get(s, {}))
        up = frozenset(mission.radio_nodes) - down
        at = {u: location_at(paths[u], s) for u in mission.uavs}
        groups, holdings = advance(network, holdings, at, sites, up)
        recorder.record(s, holdings)
        lines.append(
            {
                "step": s,
                "uavs": {
                    u: {
                        "at": _pt(at[u]),
                        "status": status[u],
                        "radio": u not in down,
                        "pictures": sorted(holdings[u]),
                    }
                    for u in mission.uavs
                },
                "down": sorted(down),
                "blocked": [],
                "links": sorted(sorted(p) for p in linked_pairs(mission, at, up)),
                "contact": sorted((sorted(g) for g in groups), key=lambda g: g[0]),
                "holders": {n: sorted(ts) for n, ts in sorted(holdings.items()) if ts},
                "base_pictures": sorted(holdings[mission.base]),
                "received": dict(sorted(recorder.received.items())),
                "events": [{"kind": "fail", "subjects": fresh}] if fresh else [],
                "agents": {u: dict(a) for u, a in agents.get(s, {}).items()},
            }
        )
    if summary:
        lines.append({"summary": recorder.metrics().to_dict()})
    return lines


def trace_text(lines: Sequence[Mapping[str, Any]]) -> str:
    """JSON Lines as the simulator writes them: keys sorted, one object per line."""
    return "".join(json.dumps(line, sort_keys=True) + "\n" for line in lines)
