"""Properties of the world model over random tiny missions and random legal paths."""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.missions import tiny_mission
from uavdsl.model import Mission, Point, squared_distance
from uavdsl.world.contact import AwareNetwork, linked_pairs
from uavdsl.world.metrics import evaluate

INF = float("inf")


@dataclass(frozen=True)
class Scenario:
    mission: Mission
    paths: dict[str, tuple[Point, ...]]
    relay_at: dict[str, Point]
    target_at: dict[str, Point]
    uav_at: dict[str, Point]


@st.composite
def scenarios(draw: st.DrawFn) -> Scenario:
    points = sorted(
        draw(st.sets(st.tuples(st.integers(0, 6), st.integers(0, 6)), min_size=2, max_size=8))
    )
    pick = st.sampled_from(points)
    target_at = {f"t{i}": draw(pick) for i in range(draw(st.integers(1, 3)))}
    relay_at = {f"r{i}": draw(pick) for i in range(draw(st.integers(0, 2)))}
    uav_at = {f"u{i}": draw(pick) for i in range(draw(st.integers(1, 3)))}
    mission = tiny_mission(
        base=points[0],
        targets=target_at,
        relays=relay_at,
        uavs=uav_at,
        locations=points,
        radio_range=draw(st.integers(1, 5)),
        move_range=draw(st.integers(1, 4)),
        horizon=7,
    )
    paths = {}
    for u, here in uav_at.items():
        path = [here]
        for _ in range(draw(st.integers(0, mission.horizon))):
            path.append(draw(st.sampled_from((path[-1], *mission.neighbours[path[-1]]))))
        paths[u] = tuple(path)
    return Scenario(mission, paths, relay_at, target_at, uav_at)


def _renamed(s: Scenario) -> tuple[Mission, dict[str, tuple[Point, ...]], dict[str, str]]:
    """The same world with every name changed and the declaration orders reversed."""
    new = {n: f"Z_{n}_renamed" for n in (*s.relay_at, *s.target_at, *s.uav_at)}
    mission = tiny_mission(
        base=s.mission.position[s.mission.base],
        base_name="Home",
        targets={new[t]: p for t, p in reversed(s.target_at.items())},
        relays={new[r]: p for r, p in reversed(s.relay_at.items())},
        uavs={new[u]: p for u, p in reversed(s.uav_at.items())},
        locations=s.mission.locations,
        radio_range=s.mission.radio_range,
        move_range=s.mission.move_range,
        horizon=s.mission.horizon,
    )
    return mission, {new[u]: p for u, p in s.paths.items()}, new


@settings(max_examples=60, deadline=None)
@given(scenarios(), st.sampled_from(("aware", "optimistic", "unaware")))
def test_metrics_do_not_depend_on_names_or_declaration_order(s: Scenario, model: str):
    before = evaluate(s.mission, s.paths, model).metrics
    mission, paths, new = _renamed(s)
    after = evaluate(mission, paths, model).metrics
    assert after.length == before.length
    assert after.staleness == before.staleness
    assert {t: after.targets[new[t]] for t in s.target_at} == dict(before.targets)


@settings(max_examples=60, deadline=None)
@given(scenarios())
def test_more_network_never_delivers_later(s: Scenario):
    metrics = {m: evaluate(s.mission, s.paths, m).metrics for m in ("optimistic", "aware")}
    metrics["unaware"] = evaluate(s.mission, s.paths, "unaware").metrics

    def received(model: str, t: str) -> float:
        r = metrics[model].targets[t].received
        return INF if r is None else r

    def length(model: str) -> float:
        n = metrics[model].length
        return INF if n is None else n

    assert length("optimistic") <= length("aware") <= length("unaware")
    for t in s.target_at:
        assert received("optimistic", t) <= received("aware", t) <= received("unaware", t)
        # Pictures are taken by standing at the target, whatever the network.
        assert len({metrics[m].targets[t].taken for m in metrics}) == 1


def _components(nodes: list[str], pairs: tuple[tuple[str, str], ...]) -> set[frozenset[str]]:
    """Connected components by plain breadth-first search, the obvious way."""
    adjacent: dict[str, set[str]] = {n: set() for n in nodes}
    for a, b in pairs:
        adjacent[a].add(b)
        adjacent[b].add(a)
    seen: set[str] = set()
    found = set()
    for n in nodes:
        if n in seen:
            continue
        group, frontier = {n}, [n]
        while frontier:
            for m in adjacent[frontier.pop()]:
                if m not in group:
                    group.add(m)
                    frontier.append(m)
        seen |= group
        found.add(frozenset(group))
    return found


@settings(max_examples=80, deadline=None)
@given(scenarios(), st.data())
def test_aware_contact_is_the_transitive_closure_of_links(s: Scenario, data: st.DataObject):
    m = s.mission
    network = AwareNetwork(m)
    up = frozenset(data.draw(st.sets(st.sampled_from(m.radio_nodes))))
    for step in range(m.horizon + 1):
        where = {u: p[min(step, len(p) - 1)] for u, p in s.paths.items()}
        pairs = linked_pairs(m, where, up)
        positions = {**{n: m.position[n] for n in m.radio_nodes}, **where}
        live = [n for n in m.radio_nodes if n in up]
        naive = {
            (a, b)
            for i, a in enumerate(live)
            for b in live[i + 1 :]
            if squared_distance(positions[a], positions[b]) <= m.radio_range**2
        }
        assert set(pairs) == naive
        groups = network.contact_groups(where, up)
        assert set(groups) == _components(list(m.radio_nodes), pairs)
        assert sorted(n for g in groups for n in g) == sorted(m.radio_nodes)
