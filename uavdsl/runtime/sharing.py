"""Plans told over the radio (the mission's ``share plans``, docs/agents.md).

With plan sharing on, every agent tells each plan it adopts, and once its goal
is achieved that it stays, to the partners it is in radio contact with,
directly or through relays and other UAVs. A partner hears a plan at the first
step after it was made at which the two are in contact, once per plan, and
from then on expects that UAV to follow it instead of the mission plan
(:meth:`uavdsl.runtime.reasoning.Reasoner.hear`). Plans travel with the radio
beacons, so what is heard depends on contact alone, never on the network's
losses or its bandwidth; a UAV no longer under its controller's command
(aborted, lost, diverted) tells nothing.

The simulator keeps the :class:`PlanBoard` (it is not part of any agent): it
is where the told plans wait for their listeners. It hands them over as part
of each :class:`~uavdsl.runtime.observation.Observation`, so that an agent
still learns about the world through its observations alone.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Collection, Mapping

from uavdsl.model import Point
from uavdsl.runtime.agent import Decision
from uavdsl.runtime.observation import Observation, ToldPlan

__all__ = ["PlanBoard"]


class PlanBoard:
    """Every UAV's last told plan, and which partner has heard which."""

    def __init__(self, mission_plan: Mapping[str, tuple[Point, ...]]) -> None:
        self._latest = {u: ToldPlan(u, 0, path) for u, path in mission_plan.items()}
        """Each UAV's plan as its partners may know it: the mission plan until it tells one."""
        self._told: set[str] = set()
        self._heard: set[tuple[str, str, int]] = set()
        """(listener, teller, the step of the teller's plan)."""

    def tell(self, decisions: Mapping[str, Decision]) -> None:
        """Take the plans adopted at this step: a new plan, or a stay once done."""
        for uav, d in decisions.items():
            if d.plan is not None or (d.done and not self._stays(uav, d.step, d.move_to)):
                self._latest[uav] = ToldPlan(uav, d.step, d.plan or (d.move_to,))
                self._told.add(uav)

    def _stays(self, uav: str, step: int, at: Point) -> bool:
        """Whether ``uav``'s plan as known already has it stay at ``at`` from ``step`` on."""
        told = self._latest[uav]
        return told.path[-1] == at and step - told.step >= len(told.path) - 1

    def deliver(self, observation: Observation, tellers: Collection[str]) -> Observation:
        """``observation`` with the plans its UAV hears now: those of ``tellers`` (the UAVs
        under their controller's command) in contact with it that it has not heard yet."""
        heard = []
        for v in sorted(observation.in_contact):
            if v not in self._told or v not in tellers:
                continue
            told = self._latest[v]
            key = (observation.uav, v, told.step)
            if key in self._heard:
                continue
            self._heard.add(key)
            heard.append(told)
        if not heard:
            return observation
        return dataclasses.replace(observation, told=tuple(heard))
