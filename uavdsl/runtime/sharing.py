"""Plans told over the radio (the mission's ``share plans``, docs/agents.md).

With plan sharing on, every agent tells each plan it adopts, and once its goal
is achieved that it stays, to the partners it is in radio contact with (a plan
on the course its last one already told is no news, and is not told),
directly or through relays and other UAVs. A partner hears a plan once: with
its next observation when the two are in contact as the plan is made, else at
the first later step at which they are, and with it every earlier plan of that
UAV it missed while out of contact, so that it knows the UAV's whole course
since the mission plan. From then on it expects that UAV to follow the last
plan instead of the mission plan, and believes it followed the earlier ones in
turn (:meth:`uavdsl.runtime.reasoning.Reasoner.hear`). Plans travel with the
radio beacons, so what is heard depends on contact alone, never on the
network's losses or its bandwidth; a UAV no longer under its controller's
command (aborted, lost, diverted) tells nothing.

The simulator keeps the :class:`PlanBoard` (it is not part of any agent): it
is where the told plans wait for their listeners. It hands them over as part
of each :class:`~uavdsl.runtime.observation.Observation`, so that an agent
still learns about the world through its observations alone.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Collection, Mapping, Sequence
from typing import TYPE_CHECKING

from uavdsl.model import Point
from uavdsl.runtime.observation import Observation, ToldPlan

if TYPE_CHECKING:  # the agent module uses yields_to below
    from uavdsl.runtime.agent import Decision

__all__ = ["PlanBoard", "yields_to"]


class PlanBoard:
    """Every UAV's told plans, and how far each partner has heard them."""

    def __init__(self, mission_plan: Mapping[str, tuple[Point, ...]]) -> None:
        self._told: dict[str, list[ToldPlan]] = {
            u: [ToldPlan(u, 0, path)] for u, path in mission_plan.items()
        }
        """Each UAV's plans in the order made, the mission plan first (never told: every
        agent knows it)."""
        self._heard: dict[tuple[str, str], int] = {}
        """(listener, teller) -> how many of the teller's plans the listener knows."""
        self._reached: dict[str, set[str]] = {}
        """listener -> the tellers that told a plan while in contact with it, since its
        last observation: it hears them with its next one, in contact or not."""

    def tell(
        self, decisions: Mapping[str, Decision], in_contact: Mapping[str, Collection[str]]
    ) -> None:
        """Take the plans adopted at this step, a new plan or a stay once done, unless
        the UAV's last plan already has it fly that course (then there is no news).

        ``in_contact``: the radio nodes each UAV is in contact with at this step (its
        observation's). The partners among them hear the plan at once: before they
        move, with their next observation.
        """
        for uav, d in decisions.items():
            path = d.plan if d.plan is not None else (d.move_to,) if d.done else None
            if path is not None:
                plan = ToldPlan(uav, d.step, path)
                if not _same_course(self._told[uav][-1], plan):
                    self._told[uav].append(plan)
                    for listener in in_contact.get(uav, ()):
                        if listener in self._told:  # a UAV: relays and the base listen to none
                            self._reached.setdefault(listener, set()).add(uav)

    def deliver(self, observation: Observation, tellers: Collection[str]) -> Observation:
        """``observation`` with the plans its UAV hears now, each teller's in the order
        they were made: those it has not heard yet of ``tellers`` (the UAVs under their
        controller's command) in contact with it, and of the UAVs that told it one at
        the step before, in contact then."""
        heard: list[ToldPlan] = []
        reached = self._reached.pop(observation.uav, set())
        # A relay or the base tells nothing, nor does a UAV out of its controller's
        # command (a plan it told before it left it was heard at once, or is lost).
        in_contact = {v for v in observation.in_contact if v in tellers}
        for v in sorted(in_contact | reached):
            key = (observation.uav, v)
            plans = self._told[v]
            heard.extend(plans[self._heard.get(key, 1) :])
            self._heard[key] = len(plans)
        if not heard:
            return observation
        return dataclasses.replace(observation, told=tuple(heard))


def _same_course(before: ToldPlan, after: ToldPlan) -> bool:
    """Whether ``before`` has its UAV where ``after`` has it at every step from ``after``'s
    on (each plan staying at its end): a UAV waiting for a transfer replans the same stay
    at every step, and its partners need not hear it again."""
    end = max(before.step + len(before.path), after.step + len(after.path))
    return all(before.at(s) == after.at(s) for s in range(after.step, end))


def yields_to(
    uav: str, uavs: Sequence[str], own_plan: int | None, told: Sequence[ToldPlan]
) -> str | None:
    """The partner that ``uav`` lets replan first when a plan it just heard breaks its own.

    Two partners that replan at the same step each plan on the other's old plan;
    meeting again, each hears a plan that breaks its own, and both would replan
    again, on each other's stale plans, step after step (on the bench's
    144-location mission with 3 UAVs, two of them swapped roles for six steps).
    So the one later in the mission's UAV order (``uavs``) keeps its plan for a
    step when a plan it heard was made no later than its own (made at step
    ``own_plan``; ``None``: it flies the mission plan, which every partner knows):
    that partner could not know it, hears it now too, and replans on it; the next
    step shows whether ``uav``'s plan holds then. ``None``: replan now.
    """
    if own_plan is None:
        return None
    for plan in told:
        if plan.step <= own_plan and uavs.index(plan.uav) < uavs.index(uav):
            return plan.uav
    return None
