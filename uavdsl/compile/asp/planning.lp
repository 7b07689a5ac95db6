% planning.lp -- the mission planner's own part: which moves to try, the goal,
% the objectives and the pruning. Agents that reuse the domain modules
% (motion, network, pictures) for diagnosis leave this module out.
%
% Instance facts used: uav/1, target/1, objective/2, length_bound/1, twin/2, rank/2.
% Run with clingo's incremental mode: base, then step(t) and check(t) for
% t = 1, 2, ...; query(t) is true only for the current horizon t.

% clingo's incremental mode drives the horizon when run with plain clingo;
% instance.lp sets imax (and imin for the staleness-first order).
#include <incmode>.

#program base.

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

#external query(t).

% The goal: at the horizon the base has pictures of all targets.
:- query(t), target(T), not delivered(T,t).

% Lower bound: no plan is shorter than length_bound (computed by the compiler
% from shortest paths), so those horizons fail at once instead of by search.
:- query(t), length_bound(B), t < B.

% The objectives, lexicographic by priority (the higher priority first):
% total staleness = number of (target, step) pending, length = number of
% unfinished steps.
#minimize{ 1@P,T,t : pending(T,t), objective(staleness,P) }.
#minimize{ 1@P,t : unfinished(t), objective(length,P) }.
