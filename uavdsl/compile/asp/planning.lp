% planning.lp -- the mission planner's own part: which moves to try, the goal,
% the objectives and the pruning. Agents that reuse the domain modules
% (motion, network, pictures) for diagnosis leave this module out.
%
% Instance facts used: uav/1, base/1, target/1, objective/2, first_objective/1,
% length_bound/1, twin/2, rank/2, tie_break/1.
% Run with clingo's incremental mode: base, then step(t) and check(t) for
% t = 1, 2, ...; query(t) is true only for the current horizon t.

% clingo's incremental mode drives the horizon when run with plain clingo;
% instance.lp sets imax (and imin for the staleness-first order).
#include <incmode>.

#program base.

#defined tie_break/1.

% The tie-break (below) is on unless the driver switches it off: uavdsl proves
% the objectives with it off, then improves it for a bounded effort only.
#external tie_break_on. [true]

% Every term of the two objectives is conditioned on scored, an external that
% is always true. Why: the driver asks for "better than the best plan so far"
% with an initial bound (clingo's --opt-mode=opt,<bound>), and clasp's
% branch-and-bound misreads such a bound on a level whose cost has a part
% fixed before the search (here unfinished(t) for t < length_bound, forced
% by the redundant constraint below): a bound below that part on a lower
% level made the search unsatisfiable even where a higher level could still
% improve (staleness first, best 3/3: "staleness at most 3, and length at
% most 2 if equal" refused the plan of staleness 2 and length 4, so a plan
% that was not optimal was reported proven). Behind an external no term is
% fixed in advance, and the bound reads lexicographically, as intended
% (tests/solve/test_optimality.py has the case).
#external scored. [true]

#show.
#show taken/2.
#show received/2.
#show o/2.

% together(U,V,S): twins (identical UAVs with the same start, see below) have
% been at the same location at every step up to S.
together(U,V,0) :- twin(U,V).

#program step(t).

% Generate: each UAV makes at most one move per step, to a neighbour of where
% it is (move_ok/3 from motion.lp); no move means it stays.
{ o(move(U,M),t-1) : move_ok(U,M,t-1) } 1 :- uav(U).

% Symmetry breaking. Twins are interchangeable: swapping their paths gives a
% plan with the same metrics. So only the plan whose twin paths are in
% lexicographic order (by the rank/2 of the locations) is kept: at the first
% step where U and V part, U must be at the lower-ranked location. Sorting
% the paths of any plan gives such a plan, so the optimum is unchanged.
together(U,V,t) :- together(U,V,t-1), h(at(U,L),t), h(at(V,L),t).
:- together(U,V,t-1),
   #sum{ I,1 : h(at(U,L),t), rank(L,I) ; -I,2 : h(at(V,L),t), rank(L,I) } > 0.

#program check(t).

#show h(at(U,L),t) : h(at(U,L),t), uav(U).

% Redundant: a UAV stands at exactly one location at each step (motion.lp
% implies it, but only through a chain of rules the solver cannot see at once).
% As one cardinality constraint per UAV and step it lets the solver conclude
% "not there" for every other location as soon as it knows "here", which cuts
% the search several-fold; it removes no plan.
:- uav(U), not 1 { h(at(U,L),t) } 1.

#external query(t).

% The goal: at the horizon the base has pictures of all targets.
:- query(t), target(T), not delivered(T,t).

% The same goal without "and not before" (within(t) is never set by clingo's
% incremental mode): plans of length at most t, compared on every objective.
% uavdsl's driver uses it to solve once at the mission horizon (staleness
% first) and to improve a known plan of length t (neighbourhood search).
#external within(t).
:- within(t), target(T), not delivered(T,t).

% Lower bound: no plan is shorter than length_bound (computed by the compiler
% from shortest paths, uavdsl/compile/bounds.py), so those horizons fail at
% once instead of by search ...
:- query(t), length_bound(B), t < B.
% ... and at every step before it some picture is still missing (a redundant
% constraint, true in every plan, that spares the solver proving it).
:- length_bound(B), t < B, not unfinished(t).

% Length first: horizon t is only tried once t-1 has been refuted (by the
% driver, or by clingo's incremental mode, which stops at the first horizon
% with a model), so no plan has all pictures home at t-1. Saying so makes the
% length objective constant at t: the solver only optimizes staleness and
% need not prove the length again.
:- query(t), first_objective(length), t > 0, not unfinished(t-1).

% The objectives, lexicographic by priority (the higher priority first):
% total staleness = number of (target, step) pending, length = number of
% unfinished steps.
#minimize{ 1@P,T,t : pending(T,t), objective(staleness,P), scored }.
#minimize{ 1@P,t : unfinished(t), objective(length,P), scored }.

% Tie-break (priority 0, below both objectives, so it never changes them):
% among plans equally good on length and staleness, prefer the one whose UAVs
% spend the fewest steps out of contact with the base before the mission ends.
% It makes the returned plan depend on the mission rather than on the order in
% which the solver happens to meet equally good plans (so it survives changes
% to the search), and it keeps UAVs within the network's reach where that
% costs nothing. Only the aware strategy has a contact model
% (tie_break(contact) comes from the compiler).
#minimize{ 1@0,U,t : uav(U), base(B), unfinished(t), not h(in_contact(U,B),t),
                     tie_break(contact), tie_break_on }.
