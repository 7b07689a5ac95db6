"""Timing of :func:`uavdsl.world.metrics.evaluate` at benchmark size (not a test).

100 steps x 10 UAVs x 100 relays on a 20 x 20 lattice, random legal paths,
seeded. Run from the repository root::

    python -m tests.support.bench_world
"""

from __future__ import annotations

import random
import time

from tests.support.missions import tiny_mission
from uavdsl.world.contact import NETWORK_MODELS
from uavdsl.world.metrics import evaluate

__all__ = ["benchmark"]


def benchmark(repeat: int = 5, seed: int = 1) -> dict[str, float]:
    """Best-of-``repeat`` seconds per full evaluation, per network model."""
    rng = random.Random(seed)
    points = [(x, y) for x in range(0, 60, 3) for y in range(0, 60, 3)]
    mission = tiny_mission(
        targets={f"t{i}": p for i, p in enumerate(rng.sample(points, 10))},
        relays={f"r{i}": p for i, p in enumerate(rng.sample(points, 100))},
        uavs={f"u{i}": (0, 0) for i in range(10)},
        locations=points,
        radio_range=7,
        move_range=3,
        horizon=100,
    )
    paths = {}
    for u in mission.uavs:
        path = [mission.position[u]]
        for _ in range(mission.horizon):
            path.append(rng.choice((path[-1], *mission.neighbours[path[-1]])))
        paths[u] = path
    timings = {}
    for model in NETWORK_MODELS:
        best = float("inf")
        for _ in range(repeat):
            start = time.perf_counter()
            evaluate(mission, paths, model, stop_at_goal=False)
            best = min(best, time.perf_counter() - start)
        timings[model] = best
    return timings


if __name__ == "__main__":
    for name, seconds in benchmark().items():
        print(f"{name:10} {seconds * 1000:7.1f} ms per 100-step evaluation")
