% pictures.lp -- taking, sharing and delivering pictures; the metrics
% (docs/world-model.md).
%
% Fluent  h(has(N,T),S): radio node N holds a picture of target T at S.
% Instance facts used: base/1, relay/1, uav/1, target/1, target_at/2.
% Provided by the strategy module (aware.lp, optimistic.lp, unaware.lp):
%   pool(N,P,S)   node N puts its pictures into pool P at S;
%   share(P,Q,S)  pool P receives everything pool Q has at S (reflexive).
% A node in no pool keeps its pictures to itself.
%
% Sharing works on pools (whole contact groups, or whole intact relay
% components inside them), not on pairs of nodes: each picture is collected
% once per pool and handed out once per node, which keeps the grounding
% linear in the number of nodes instead of quadratic.

#program base.

% withheld(N,T,S): the sharing of S does not give N the picture of T. Never
% derived in the planner; the agents' transfer.lp derives it from a transfer
% that did not complete on the unreliable network.
#defined withheld/3.

% The radio nodes hold pictures: the base, the relays and the UAVs.
node(N) :- base(N).
node(N) :- relay(N).
node(N) :- uav(N).

#program step(t).

% Nodes never lose pictures: what N held at S-1 it still owns at S.
own(N,T,t) :- h(has(N,T),t-1).

#program check(t).

% Taking a picture: a UAV standing at a target's location at S (step 0 included).
own(U,T,t) :- uav(U), h(at(U,L),t), target_at(T,L).

% Sharing at S: a pool collects what its nodes own, then every node of a pool
% holds what the pools it shares with collected -- within the same step, so a
% picture taken at S by a UAV in contact with the base is at the base at S.
pool_owns(P,T,t) :- pool(N,P,t), own(N,T,t).
pool_has(P,T,t) :- share(P,Q,t), pool_owns(Q,T,t).
h(has(N,T),t) :- own(N,T,t).
h(has(N,T),t) :- pool(N,P,t), pool_has(P,T,t), not withheld(N,T,t).

% The metrics.
% held(T,S): some UAV holds a picture of T; taken(T,S): the first such step.
held(T,t) :- uav(U), h(has(U,T),t).
taken(T,t) :- held(T,t), not held(T,t-1).
% delivered(T,S): the base has a picture of T; received(T,S): the first such step.
delivered(T,t) :- base(B), h(has(B,T),t).
received(T,t) :- delivered(T,t), not delivered(T,t-1).
% pending(T,S): taken but not yet received. Pictures are never lost, so T is
% pending exactly at the steps taken(T)..received(T)-1 and the number of those
% steps is its staleness; counting one per step keeps the objective additive
% over steps, which is what the incremental horizon needs.
pending(T,t) :- held(T,t), not delivered(T,t).
% unfinished(S): some picture is not at the base at S; the mission length is
% the number of unfinished steps (the first step with all pictures at the base).
unfinished(t) :- target(T), not delivered(T,t).
