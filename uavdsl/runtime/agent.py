"""One agent per UAV: the observe-explain-replan loop (docs/agents.md).

An agent is built from an :class:`AgentBriefing` only: the mission's static
description (map, radio nodes, ranges -- no events), its UAV's name and the
mission plan. After that it receives nothing but
:class:`~uavdsl.runtime.observation.Observation` values. This module does not
import the simulator's world, and the briefing holds frozen, copied data, so
an agent cannot read the ground truth by construction.

The loop, one call of :meth:`Agent.decide` per step ``n``::

    H := H + observe(n)                   # with plan sharing, + the plans heard
    if observe(n) shows every picture at the base: stay, done
    if not consistent(H):                 # the paper's unexpected(H)
        H := explain(H)                   # the minimal exogenous actions
    if goal_achieved(H): stay, done
    if H was unexpected: P := compute_plan(G, H, P)
    A := next_action(P); H := record(H, A)

The goal seen needs no reasoning: every model of the history, explained or
not, has the pictures observed at the base, and nothing planned then is flown.
Otherwise the consistency check comes before ``goal_achieved`` (the paper
checks the goal first): with an inconsistent history every conclusion holds,
so the goal would look achieved.

A UAV whose own radio is down, or which finds no plan, follows the mission's
lost-link behaviour (``lost link return|hold``, default ``return``): it flies a
shortest path to the base's location and stays there (its pictures then reach
the base by radio or on arrival), or it holds where it is. While its radio is
down it does not reason (it cannot learn anything about the others); when the
radio works again it replans. Every step spent so is marked in the
:class:`Decision` (``lost_link``), and the simulation reports the UAV as
``lost-link`` rather than ``active``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from uavdsl.model import Mission, Point
from uavdsl.plan import Plan
from uavdsl.runtime.observation import Observation, ToldPlan, literal_text
from uavdsl.runtime.reasoning import (
    CONFLICT_BUDGET,
    CallStats,
    Explanation,
    PlanOutcome,
    Reasoner,
)
from uavdsl.runtime.routes import shortest_path
from uavdsl.runtime.sharing import yields_to

__all__ = [
    "AgentBriefing",
    "Decision",
    "ExplanationRecord",
    "ReplanRecord",
    "AgentReport",
    "brief",
    "Agent",
    "BlindAgent",
]


@dataclass(frozen=True)
class AgentBriefing:
    """What an agent is told before the mission: the static mission, its UAV, the mission plan.

    ``mission`` has no events and read-only copies of its mappings;
    ``mission_plan`` maps every UAV to its path (a tuple) in a read-only mapping.
    """

    mission: Mission
    uav: str
    mission_plan: Mapping[str, tuple[Point, ...]]
    predicted_length: int | None = None
    """The mission length the mission plan promises (``None``: it does not reach the goal)."""


def brief(mission: Mission, plan: Plan, uav: str) -> AgentBriefing:
    """The briefing of ``uav``: ``mission`` without its events (ground truth), ``plan``'s paths."""
    static = dataclasses.replace(
        mission,
        events=(),
        position=MappingProxyType(dict(mission.position)),
        spans=MappingProxyType({}),
    )
    paths = {u: tuple(plan.paths.get(u, (mission.position[u],))) for u in mission.uavs}
    return AgentBriefing(static, uav, MappingProxyType(paths), plan.metrics.length)


@dataclass(frozen=True)
class Decision:
    """What an agent did at one step: its action and anything worth reporting."""

    step: int
    move_to: Point
    done: bool = False
    unexpected: tuple[str, ...] = ()
    explanation: tuple[str, ...] | None = None
    replanned: bool = False
    plan: tuple[Point, ...] | None = None
    note: str | None = None
    lost_link: str | None = None
    """The lost-link behaviour followed at this step (``return`` or ``hold``), if any."""
    heard: tuple[tuple[str, int], ...] = ()
    """The plans it heard at this step (plan sharing): each partner, and the step its
    plan was made at."""

    @property
    def noteworthy(self) -> bool:
        return bool(
            self.unexpected
            or self.explanation is not None
            or self.replanned
            or self.note
            or self.lost_link
            or self.heard
        )


@dataclass(frozen=True)
class ExplanationRecord:
    """An explanation accepted at ``step``, for the report."""

    step: int
    unexpected: tuple[str, ...]
    hypotheses: tuple[str, ...]
    occurrences: tuple[str, ...]
    cost: int
    optimal: bool

    def to_dict(self) -> dict[str, object]:
        return {
            "step": self.step,
            "unexpected": list(self.unexpected),
            "hypotheses": list(self.hypotheses),
            "occurrences": list(self.occurrences),
            "cost": self.cost,
            "optimal": self.optimal,
        }


@dataclass(frozen=True)
class ReplanRecord:
    """A new plan made at ``step``: the agent's path from then on and what it predicts.

    ``fallback`` is set when no plan was found and the safe behaviour was used.
    """

    step: int
    path: tuple[Point, ...]
    received: Mapping[str, int]
    reaches_goal: bool
    optimal: bool
    fallback: bool = False

    def to_dict(self) -> dict[str, object]:
        return {
            "step": self.step,
            "path": [list(p) for p in self.path],
            "received": dict(self.received),
            "reaches_goal": self.reaches_goal,
            "optimal": self.optimal,
            "fallback": self.fallback,
        }


@dataclass(frozen=True)
class AgentReport:
    """Everything one agent reports after the simulation."""

    uav: str
    explanations: tuple[ExplanationRecord, ...]
    plans: tuple[ReplanRecord, ...]
    notes: tuple[tuple[int, str], ...]
    done_at: int | None
    calls: tuple[CallStats, ...] = field(default=(), compare=False)
    ground_seconds: float = field(default=0.0, compare=False)
    ground_steps: int = field(default=0, compare=False)
    """The last step the agent's history program was ground to: the last step it observed."""
    work: int = field(default=0, compare=False)
    """The size of every program it solved, summed (``limits.MAX_REASONING_WORK``)."""

    @property
    def replans(self) -> int:
        return len(self.plans)

    @property
    def budget_hits(self) -> int:
        """Reasoning calls that their conflict budget stopped (the same on every machine)."""
        return sum(1 for c in self.calls if c.stopped_by == "budget")

    @property
    def timeouts(self) -> int:
        """Reasoning calls that the wall-clock safety net stopped (each makes a run not
        reproducible)."""
        return sum(1 for c in self.calls if c.stopped_by == "wall-clock")

    def to_dict(self) -> dict[str, object]:
        return {
            "replans": self.replans,
            "explanations": [e.to_dict() for e in self.explanations],
            "plans": [p.to_dict() for p in self.plans],
            "notes": [{"step": s, "note": n} for s, n in self.notes],
            "done_at": self.done_at,
            "timeouts": self.timeouts,
            "budget_hits": self.budget_hits,
            "budget_steps": sorted({c.step for c in self.calls if c.stopped_by == "budget"}),
            "timeout_steps": sorted({c.step for c in self.calls if c.stopped_by == "wall-clock"}),
        }

    @property
    def reproducible(self) -> bool:
        """No reasoning call of this agent was stopped by the wall-clock safety net."""
        return self.timeouts == 0


class BlindAgent:
    """The baseline the paper argues against: executes the mission plan, never reasons."""

    def __init__(self, briefing: AgentBriefing) -> None:
        self.uav = briefing.uav
        self._path = briefing.mission_plan[briefing.uav]

    def decide(self, observation: Observation) -> Decision:
        n = observation.step
        nxt = self._path[min(n + 1, len(self._path) - 1)]
        return Decision(step=n, move_to=nxt)

    def report(self) -> AgentReport:
        return AgentReport(self.uav, (), (), (), None)


class Agent:
    """A UAV's controller with its local history and its current plan; see the module docstring."""

    def __init__(
        self,
        briefing: AgentBriefing,
        *,
        time_limit: float | None = None,
        seed: int = 0,
        reuse: bool = True,
        conflicts: int = CONFLICT_BUDGET,
        share_plans: bool = False,
    ) -> None:
        self.uav = briefing.uav
        self.mission = briefing.mission
        self.reasoner = Reasoner(
            briefing.mission,
            briefing.uav,
            briefing.mission_plan,
            time_limit=time_limit,
            seed=seed,
            reuse=reuse,
            furthest=_furthest(briefing),
            conflicts=conflicts,
            share_plans=share_plans,
        )
        self._path: dict[int, Point] = dict(enumerate(briefing.mission_plan[briefing.uav]))
        self._explanations: list[ExplanationRecord] = []
        self._plans: list[ReplanRecord] = []
        self._notes: list[tuple[int, str]] = []
        self._done_at: int | None = None
        self._goal_step = briefing.predicted_length
        self._lost: str | None = None
        """Why the UAV follows its lost-link behaviour (``radio``, ``no plan``), or ``None``."""

    @property
    def done(self) -> bool:
        return self._done_at is not None

    def _planned(self, step: int, here: Point) -> Point:
        last = max(self._path)
        return self._path.get(step, self._path[last] if step > last else here)

    def _adopt(self, step: int, path: tuple[Point, ...]) -> None:
        for s in [s for s in self._path if s >= step]:
            del self._path[s]
        self._path.update({step + i: p for i, p in enumerate(path)})

    def _fallback(self, obs: Observation) -> tuple[Point, ...]:
        """The lost-link path: ``hold`` stays; ``return`` is a shortest path to the base's
        location, avoiding known blocks (or a stay when none is left)."""
        if self.mission.lost_link == "hold":
            return (obs.at,)
        home = self.mission.position[self.mission.base]
        blocked = self.reasoner.blocked_pairs
        route = shortest_path(self.mission.neighbours, obs.at, home.__eq__, blocked)
        return route if route is not None else (obs.at,)

    def _lost_words(self) -> str:
        if self.mission.lost_link == "hold":
            return "lost link: holds where it is"
        return "lost link: returns to the base"

    def _yields_to(self, told: tuple[ToldPlan, ...]) -> str | None:
        mine = self._plans[-1].step if self._plans else None
        return yields_to(self.uav, self.mission.uavs, mine, told)

    def _radio_down(self, observation: Observation) -> Decision:
        """A step with the UAV's own radio down: follow the lost-link behaviour, no reasoning."""
        return self._without_reasoning(observation, "radio", "its radio is down")

    def give_up(self, observation: Observation) -> Decision:
        """A step after the simulation's reasoning budget is spent (``MAX_REASONING_WORK``):
        the lost-link behaviour, without reasoning, for the rest of the simulation."""
        if self.done:
            return Decision(step=observation.step, move_to=observation.at, done=True)
        return self._without_reasoning(
            observation, "spent", "the simulation's reasoning budget is spent"
        )

    def _without_reasoning(self, observation: Observation, why: str, words: str) -> Decision:
        n, here = observation.step, observation.at
        note = None
        if self._lost != why:
            self._lost = why
            self._goal_step = None
            self._adopt(n, self._fallback(observation))
            note = f"{words}; {self._lost_words()}"
            self._notes.append((n, note))
        nxt = self._planned(n + 1, here)
        if why != "spent":  # the history is kept only while the agent may reason again
            self.reasoner.record(n, nxt if nxt != here else None)
        return Decision(step=n, move_to=nxt, note=note, lost_link=self.mission.lost_link)

    def decide(self, observation: Observation) -> Decision:
        """Run one turn of the loop on the observation of step ``n``; return the action of ``n``."""
        n, here = observation.step, observation.at
        if observation.uav != self.uav:
            raise ValueError(f"agent {self.uav} received {observation.uav}'s observation")
        if self.done:
            return Decision(step=n, move_to=here, done=True)
        if self._lost == "spent":
            return self.give_up(observation)
        r = self.reasoner
        literals = r.observe(observation)
        for told in observation.told:
            r.hear(told)
        heard = tuple((t.uav, t.step) for t in observation.told)
        if not observation.radio:
            return self._radio_down(observation)
        if self._sees_the_goal(observation):
            # The goal is observed, not inferred: no explanation of the step can change it
            # (every model of the explained history has the observed pictures), and
            # none would be flown. The paper's loop checks the goal first too.
            return self._finish(n, here, [], heard=heard)
        unexpected: tuple[str, ...] = ()
        explanation: Explanation | None = None
        notes: list[str] = []
        yielded = False
        resumed = self._lost == "radio"
        if resumed:
            self._lost = None
            notes.append("its radio works again; replanning")
        future = {s: p for s, p in self._path.items() if s > n}
        holds = r.plan_holds(n, future, self._goal_step)
        consistent: bool | None = True
        if holds is None:
            notes.append(f"the reality check {r.stop_reason}; assuming nothing unexpected")
        elif not holds:
            consistent = r.consistent(n)
            if consistent is None:
                notes.append(f"the reality check {r.stop_reason}; replanning")
            elif consistent and (first := self._yields_to(observation.told)) is not None:
                yielded = True
                notes.append(
                    f"{first}'s plan crosses its own: it keeps it a step while {first} replans"
                )
            elif consistent:
                notes.append(
                    "the plan no longer reaches the goal from the state it believes the world is in"
                )
            else:
                unexpected = tuple(literal_text(lit, n) for lit in r.expected(n, literals))
                first = len(r.calls)
                explanation = r.explain(n)  # one call, or two with the dating
                stopped = [c for c in r.calls[first:] if c.stopped_by is not None]
                if stopped:
                    notes.append(f"the diagnosis {r.stop_words(stopped[0])}")
                if explanation is None:
                    r.ignore(n)
                    notes.append(f"no explanation found; observations of step {n} set aside")
                else:
                    r.accept(explanation, n)
                    self._explanations.append(
                        ExplanationRecord(
                            step=n,
                            unexpected=unexpected,
                            hypotheses=tuple(h.action for h in explanation.hypotheses),
                            occurrences=tuple(h.occurrence for h in explanation.hypotheses),
                            cost=explanation.cost,
                            optimal=explanation.optimal,
                        )
                    )
        if r.goal_achieved(n):
            return self._finish(n, here, notes, unexpected, explanation, heard)
        replanned = False
        new_path: tuple[Point, ...] | None = None
        if (holds is False and not yielded) or (resumed and holds):
            outcome = r.compute_plan(n)
            if r.calls[-1].stopped_by is not None:
                notes.append(f"the plan search {r.stop_reason}")
            replanned = True
            if outcome is None:
                new_path = self._fallback(observation)
                self._goal_step = None
                self._lost = "no plan"
                notes.append(f"no plan found; {self._lost_words()}")
                self._plans.append(ReplanRecord(n, new_path, {}, False, False, fallback=True))
            else:
                self._lost = None
                new_path = outcome.path
                self._goal_step = max(outcome.received.values()) if outcome.reaches_goal else None
                if not outcome.reaches_goal:
                    notes.append("no plan reaches the goal within its lookahead; best effort")
                self._plans.append(_record(outcome))
            self._adopt(n, new_path)
        nxt = self._planned(n + 1, here)
        r.record(n, nxt if nxt != here else None)
        note = "; ".join(notes) if notes else None
        if note:
            self._notes.append((n, note))
        return Decision(
            step=n,
            move_to=nxt,
            unexpected=unexpected,
            explanation=_texts(explanation),
            replanned=replanned,
            plan=new_path,
            note=note,
            lost_link=self.mission.lost_link if self._lost else None,
            heard=heard,
        )

    def _sees_the_goal(self, observation: Observation) -> bool:
        """Whether the UAV, in contact with the base, sees that it has every picture."""
        seen = observation.base_pictures
        return seen is not None and seen.issuperset(self.mission.targets)

    def _finish(
        self,
        n: int,
        here: Point,
        notes: list[str],
        unexpected: tuple[str, ...] = (),
        explanation: Explanation | None = None,
        heard: tuple[tuple[str, int], ...] = (),
    ) -> Decision:
        """The goal is achieved as far as the agent knows: it stays, and is done."""
        self._done_at = n
        self.reasoner.record(n, None)
        note = "; ".join([*notes, "goal achieved as far as it knows: stays"])
        self._notes.append((n, note))
        return Decision(
            step=n,
            move_to=here,
            done=True,
            unexpected=unexpected,
            explanation=_texts(explanation),
            note=note,
            heard=heard,
        )

    def report(self) -> AgentReport:
        return AgentReport(
            uav=self.uav,
            explanations=tuple(self._explanations),
            plans=tuple(self._plans),
            notes=tuple(self._notes),
            done_at=self._done_at,
            calls=tuple(self.reasoner.calls),
            ground_seconds=self.reasoner.ground_seconds,
            ground_steps=self.reasoner.bound,
            work=self.reasoner.work,
        )


def _furthest(briefing: AgentBriefing) -> int | None:
    """The furthest step the mission plan needs (``None``: the whole horizon)."""
    if briefing.predicted_length is None:
        return None
    return max(briefing.predicted_length, *(len(p) - 1 for p in briefing.mission_plan.values()))


def _texts(explanation: Explanation | None) -> tuple[str, ...] | None:
    return None if explanation is None else tuple(h.action for h in explanation.hypotheses)


def _record(outcome: PlanOutcome) -> ReplanRecord:
    return ReplanRecord(
        step=outcome.step,
        path=outcome.path,
        received=outcome.received,
        reaches_goal=outcome.reaches_goal,
        optimal=outcome.optimal,
    )
