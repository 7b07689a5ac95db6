% transfer.lp -- transfers that did not complete (docs/network.md), for the agents.
%
% On the unreliable network a picture crosses a link as several messages,
% each of which may be lost or wait for capacity, so a node in contact with a
% holder of a picture may still lack it: the base, in contact with a UAV that
% holds t2, observed without t2 (obs(has(hb,t2),false,S)). The domain of
% pictures.lp cannot explain that: in it every node holds every picture of its
% contact group. This module adds the exogenous action that does, in the
% paper's style, next to break, repair, aborted and unpredictable:
%
%   o(lost_transfer(N,T),S)  the transfer of T's picture to node N during step S
%                            did not complete: N does not hold T at S+1 unless
%                            it already owned it.
%
% Its effect is the hook withheld/3 of pictures.lp (never derived in the
% planner). It is hypothesized only for what the agent can observe: pictures
% of the base and of the agent itself; and only when the mission says the
% network is unreliable (lossy_network, a fact written by reasoning.py), so
% that on the ideal network the diagnosis is exactly the paper's.
%
% Planning around it: an accepted lost transfer leaves the picture missing at
% the base, so compute_plan keeps the agent (or sends it back) in contact with
% the base until the base has the picture; every new loss is a new surprise,
% explained and planned around in turn. And compute_plan is pessimistic about
% long links: ahead of now, the agent expects the pictures it holds not to
% reach the base while it stands at a lossy_spot(L) -- a location whose link to
% the base loses half its messages or more (written by reasoning.py). So a
% plan that must still deliver moves closer to the base first. That rule is
% replan.lp's, the program compute_plan runs on: the reality checks here judge
% what the agent observes by the paper's domain.

#program base.

#defined lossy_network/0.
% transfer_node(N): a node whose pictures the agent observes.
transfer_node(B) :- base(B).
transfer_node(U) :- me(U).

#program step(t).

% Hypothesized while explaining, or part of the accepted explanation
% (accepted(E,S) -> o(E,S) is agent.lp's).
{ o(lost_transfer(N,T),t-1) } :- lossy_network, explaining(t-1), transfer_node(N), target(T).
#external accepted(lost_transfer(N,T),t-1) : transfer_node(N), target(T).

#program check(t).

% The effect: the sharing of pictures.lp does not give N the picture at t.
withheld(N,T,t) :- o(lost_transfer(N,T),t-1).

% Custody (as in delay-tolerant networking): a picture handed to another node
% over an unreliable network may never have arrived, so the agent does not
% count on others to deliver the pictures it holds. When it asks whether the
% goal is achieved, and when it reads the state it plans from (locating), then
% at every step after it last saw the base's pictures (custody(S), switched on
% by reasoning.py) the base gets the agent's pictures only while the agent
% itself is in contact with it; replan.lp applies the same rule ahead of now.
% Without this, an agent that handed its last picture to a UAV whose transfer
% failed would believe the mission done and stay where it is.
#external custody(t).
withheld(B,T,t) :- custody(t), base(B), me(U), h(has(U,T),t), not h(in_contact(U,B),t).

% A transfer can only fail where one would have happened: N did not own T
% already (nodes never lose pictures, and a UAV's own pictures need no link).
:- o(lost_transfer(N,T),t-1), own(N,T,t).

% The diagnosis counts lost transfers one below the other exogenous actions
% (weight 1 at priority 8; break, repair, aborted, block and unpredictable are
% at priority 9 in agent.lp, still above every planning objective): on an
% unreliable network a lost transfer is the everyday event, so any number of
% them is a simpler explanation than one broken relay. Otherwise a relay that
% breaks and is repaired while nobody looks (cost 2) would "explain" a picture
% that waits in a relay for many steps more cheaply than a lost transfer per
% step. Lost transfers cannot explain what is observed of contact or of the
% UAVs' locations, so they never replace the paper's events there.
#minimize{ 1@8,lost_transfer(N,T),t : o(lost_transfer(N,T),t-1), explaining(t-1) }.
