"""What one UAV observes at one step (docs/agents.md), as plain frozen data.

An :class:`Observation` holds values only (names, coordinates, booleans): no
reference to the simulator's world, so an agent that receives it cannot reach
the ground truth. The simulator builds it (:func:`uavdsl.runtime.truth.observe`);
the agent turns it into the paper's history facts ``obs(F, true|false, S)``
with :meth:`Observation.fluents`.

What is observed, and how each item becomes fluent literals:

- the UAV's own location: ``at(U, L)`` true (and false elsewhere, which the
  domain's "one location" rule already implies, so it is not listed);
- whether its own radio works: ``down(U)`` true or false;
- the pictures it holds: ``has(U, T)`` true or false for every target;
- for every other radio node ``N``: ``in_contact(U, N)`` true or false;
- the other UAVs within sensing range: ``at(V, L)`` true, and for every location
  ``L`` within sensing range and every other UAV ``V`` not there,
  ``at(V, L)`` false;
- when in contact with the base: ``has(B, T)`` true or false for every target;
- with plan sharing on (``share plans``), the plans of the partners in contact
  that it has not heard yet (:class:`ToldPlan`): they are not fluents, and
  the agent's history takes them as its expectations of those partners
  (:mod:`uavdsl.runtime.sharing`).
"""

from __future__ import annotations

from dataclasses import dataclass

from uavdsl.model import Point

__all__ = ["Fluent", "ObservedLiteral", "Observation", "ToldPlan", "fluent_text", "literal_text"]

Fluent = tuple[str, ...] | tuple[str, str, Point]
"""A fluent as a plain tuple: ``("at", uav, (x, y))``, ``("down", node)``,
``("in_contact", uav, node)``, ``("has", node, target)``."""

ObservedLiteral = tuple[Fluent, bool]
"""One observed value of one fluent: the paper's ``obs(F, true|false, S)`` without ``S``."""


@dataclass(frozen=True)
class ToldPlan:
    """A plan told over the radio: ``uav`` was at ``path[0]`` at ``step`` and follows
    ``path`` from then on, staying at its end."""

    uav: str
    step: int
    path: tuple[Point, ...]

    def at(self, step: int) -> Point:
        """Where the plan has its UAV at ``step``: its start before it, its end after it."""
        return self.path[min(max(step - self.step, 0), len(self.path) - 1)]


@dataclass(frozen=True)
class Observation:
    """Everything UAV ``uav`` observes at ``step``; see the module docstring.

    ``seen`` are the other UAVs within sensing range and where they are
    (sorted by name); ``sensed`` are the locations within sensing range (sorted;
    the others UAVs are absent from every one not listed in ``seen``).
    ``base_pictures`` is ``None`` when the UAV is not in contact with the base.
    """

    step: int
    uav: str
    at: Point
    radio: bool
    pictures: frozenset[str]
    in_contact: frozenset[str]
    """The other radio nodes it is in contact with; it is not in contact with the rest."""
    seen: tuple[tuple[str, Point], ...]
    sensed: tuple[Point, ...]
    base_pictures: frozenset[str] | None
    told: tuple[ToldPlan, ...] = ()
    """The partners' plans heard at this step (plan sharing): by partner, each partner's
    in the order it made them."""

    def fluents(
        self,
        radio_nodes: tuple[str, ...],
        uavs: tuple[str, ...],
        targets: tuple[str, ...],
        base: str,
    ) -> tuple[ObservedLiteral, ...]:
        """The observed literals, in a fixed order, given the mission's static description."""
        me = self.uav
        out: list[ObservedLiteral] = [(("at", me, self.at), True), (("down", me), not self.radio)]
        out.extend((("has", me, t), t in self.pictures) for t in targets)
        out.extend((("in_contact", me, n), n in self.in_contact) for n in radio_nodes if n != me)
        where = dict(self.seen)
        for v in uavs:
            if v == me:
                continue
            if v in where:
                out.append((("at", v, where[v]), True))
            out.extend((("at", v, p), False) for p in self.sensed if where.get(v) != p)
        if self.base_pictures is not None:
            out.extend((("has", base, t), t in self.base_pictures) for t in targets)
        return tuple(out)


def fluent_text(fluent: Fluent) -> str:
    """The paper's notation for a fluent: ``at(u1,(3,6))``, ``in_contact(u2,hb)``."""
    args = []
    for a in fluent[1:]:
        args.append(f"({a[0]},{a[1]})" if isinstance(a, tuple) else str(a))
    return f"{fluent[0]}({','.join(args)})"


def literal_text(literal: ObservedLiteral, step: int) -> str:
    """``obs(F,true|false,S)`` as the paper writes it, for reports and traces."""
    fluent, value = literal
    return f"obs({fluent_text(fluent)},{'true' if value else 'false'},{step})"
