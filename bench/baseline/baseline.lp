% baseline.lp -- the straightforward encoding of the paper's rules, kept for the
% benchmark only (bench/bench_planner.py). Strategy "aware" only.
%
% Compared with uavdsl/compile/asp: no precomputation (links are computed from
% coordinates at every step for every pair of radio nodes), the recursive
% in_contact over all radio nodes, pairwise picture sharing, no lower bound, no
% symmetry breaking. Same objectives, goal and shown atoms, so the same driver
% runs it.
%
% Two move generators (bench/baseline/encoding.py picks one with a fact):
% "neighbour" (the baseline to beat) chooses a move only among the neighbours
% of locations the UAV can have reached by then (reach/3, from the facts);
% "naive" chooses among every location, as the first version of this encoding
% did. Both then filter the move against where the UAV is, pair by pair (the
% formulation that propagates best: a linear one, "a move to L needs the UAV at
% a neighbour of L", was measured 4x slower at 64 locations), which is
% quadratic in the locations: the bench runs them up to 225 locations.

#include <incmode>.

#program base.
#show.
#show taken/2.
#show received/2.
#show o/2.

node(N) :- base(N).
node(N) :- relay(N).
node(N) :- uav(N).
h(at(U,L),0) :- start(U,L).
reach(U,L,0) :- start(U,L).

#program step(t).

{ o(move(U,L),t-1) : location(L) } 1 :- uav(U), moves(naive).
:- o(move(U,L),t-1), h(at(U,L0),t-1), not neighbour(L0,L), moves(naive).
{ o(move(U,L),t-1) : reach(U,L0,t-1), neighbour(L0,L) } 1 :- uav(U), moves(neighbour).
:- o(move(U,L),t-1), h(at(U,L0),t-1), not neighbour(L0,L), moves(neighbour).
reach(U,L,t) :- reach(U,L0,t-1), neighbour(L0,L).
reach(U,L,t) :- reach(U,L,t-1).
h(at(U,L),t) :- o(move(U,L),t-1).
-h(at(U,L),t) :- h(at(U,L),t-1), o(move(U,M),t-1), M != L.
h(at(U,L),t) :- h(at(U,L),t-1), not -h(at(U,L),t).

got(N,T,t) :- h(has(N,T),t-1).

#program check(t).

#show h(at(U,L),t) : h(at(U,L),t), uav(U).

pos(N,L,t) :- node_at(N,L).
pos(U,L,t) :- h(at(U,L),t).
link(N,M,t) :- pos(N,(X1,Y1),t), pos(M,(X2,Y2),t), N != M, radio_range(R),
               (X1-X2)**2 + (Y1-Y2)**2 <= R*R.
h(in_contact(N,M),t) :- link(N,M,t).
h(in_contact(N,M),t) :- link(N,K,t), h(in_contact(K,M),t), N != M.

got(U,T,t) :- h(at(U,L),t), target_at(T,L).
h(has(N,T),t) :- got(N,T,t).
h(has(N,T),t) :- h(in_contact(N,M),t), got(M,T,t).

held(T,t) :- uav(U), h(has(U,T),t).
taken(T,t) :- held(T,t), not held(T,t-1).
delivered(T,t) :- base(B), h(has(B,T),t).
received(T,t) :- delivered(T,t), not delivered(T,t-1).
pending(T,t) :- held(T,t), not delivered(T,t).
unfinished(t) :- target(T), not delivered(T,t).

#external query(t).
:- query(t), target(T), not delivered(T,t).
% The goal at t without "not before" (the driver's single solve, staleness first).
#external within(t).
:- within(t), target(T), not delivered(T,t).

#minimize{ 1@P,T,t : pending(T,t), objective(staleness,P) }.
#minimize{ 1@P,t : unfinished(t), objective(length,P) }.
