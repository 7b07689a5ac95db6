% motion.lp -- where the UAVs are (docs/world-model.md).
%
% Fluent  h(at(U,L),S): UAV U stands at location L at step S.
% Action  o(move(U,L),S): UAV U flies to location L during step S; it is at L at S+1.
% Instance facts used: uav/1, start/2, neighbour/2.
%
% A UAV that does not move stays (inertia); there is no "stay" action. The
% rules for step S+1 are in step(t) with S+1 = t, so the horizon can grow
% without re-grounding earlier steps (clingo's incremental mode).
%
% Only the dynamics live here; which moves are tried is planning.lp's business,
% so agents can reuse this module: agent.lp derives a UAV's own moves from its
% history (hpd/2), step by step, since a move the agent tried may have been
% refused (a blocked pair).

#program base.

% The initial state: every UAV at its start location.
h(at(U,L),0) :- start(U,L).

#program step(t).

% move_ok(U,M,S): M is a neighbour of where U is at S, so U may fly there.
% It is grounded only from locations U can actually be at, which makes the
% forward reachability of the neighbour graph prune every later rule.
move_ok(U,M,t-1) :- h(at(U,L),t-1), neighbour(L,M).

% Executability: a UAV only flies to a neighbour of its location ...
:- o(move(U,M),t-1), not move_ok(U,M,t-1).
% ... and makes at most one move per step.
:- uav(U), #count{ M : o(move(U,M),t-1) } > 1.

% Effect: after o(move(U,M),S), U is at M at S+1.
h(at(U,M),t) :- o(move(U,M),t-1).

% moved(U,S): U flew somewhere during S; it is then no longer where it was
% (a move never goes to the current location: neighbours are distinct).
moved(U,t-1) :- o(move(U,_),t-1).
-h(at(U,L),t) :- h(at(U,L),t-1), moved(U,t-1).

% Inertia: a UAV stays where it is unless something says otherwise.
h(at(U,L),t) :- h(at(U,L),t-1), not -h(at(U,L),t).
