% replan.lp -- compute_plan (docs/agents.md): the agent's own moves from now
% on, planned from the state it believes the world is in now, on top of the
% planner's domain modules motion.lp, network.lp, pictures.lp and aware.lp.
% The reality check of the current plan runs on it too (checking, below).
%
% Why a program of its own: the history program (agent.lp) holds every UAV at
% every step since 0, and while explaining, any UAV may be anywhere. Planning
% on it made the solver search the whole history again for every new plan
% (on 100 locations with 4 UAVs, 60% of a simulation's time). But once an
% explanation is accepted the past is settled: the others follow the mission
% plan, stopped (aborted) or stay where they were last seen (unpredictable),
% nodes are down exactly as the explanation says, and the pictures everyone
% holds follow. So reasoning.py reads that state at now from one model of the
% history (one in which the others move only where the observations force
% them to, see agent.lp), and this program starts there: step 0 is now, and
% only the agent's own moves are choices.
%
% Instance facts, besides the compiler's static ones (no start/2 of the
% mission; uavdsl.compile.compile_mission with starts=False), written by
% uavdsl/runtime/reasoning.py:
%   me(U)                 this agent's UAV;
%   start(V,L)            where every UAV is now (h(at(V,L),0), motion.lp);
%   believed(down(N))     the radio nodes that are down now;
%   believed(has(N,T))    the pictures every node holds now;
%   planned_move(V,M,S)   another UAV's move during step S from now: the rest
%                         of the plan it told (plan sharing) or of the mission
%                         plan, none for a UAV that aborted or moved
%                         unpredictably since (it stays);
%   blocked(L,M)          a neighbour pair the accepted explanation blocked
%                         (o(block(L,M),S)), in both directions;
%   lossy_network, lossy_spot(L)   as in transfer.lp;
%   checking              the reality check of the agent's current plan: its
%                         moves are planned_move(U,M,S) facts as the others'
%                         are, not a choice;
%   goal_by(S)            with checking, the step from now by which the plan
%                         promised the base every picture.
% Ground with base, then step(t) and check(t) for t = 1, 2, ...; last(t)
% marks the last step ground (reasoning.py grounds further when no plan
% delivers every picture within the steps ground so far).

#program base.

#defined believed/1.
#defined planned_move/3.
#defined blocked/2.
#defined lossy_network/0.
#defined lossy_spot/1.
#defined checking/0.
#defined goal_by/1.

#show.
#show received/2.

% The tie-break, the fewest moves of the agent (priority 1 below): proved in
% the same call as the mission's objectives, unless that proof is too long
% (reasoning.py's MOVES_BUDGET). Then reasoning.py grounds this program again
% with the fact two_calls and solves it twice: first the objectives alone,
% then, with fewest_moves on and every received(T,S) of the plan found
% assumed, the fewest moves among the plans that deliver each picture at the
% same step. Every such plan is as good as the first, so the plan is still
% optimal, and with the deliveries fixed few plans remain to compare: on the
% bench's 144 locations, 5 574 + 2 267 conflicts for a plan of 13 moves, the
% fewest of all, which one call had not proven after 60 000
% (docs/performance.md). Without two_calls the program is ground exactly as
% it was before the tie-break had two calls.
#defined two_calls/0.
#external fewest_moves : two_calls.

% The state now: h(F,0) for every fluent F the agent believes holds now.
h(F,0) :- believed(F).

% Step 0 is the believed state, sharing included: the sharing of now already
% happened in the history, and on the unreliable network some of it did not
% complete (o(lost_transfer(N,T),S), transfer.lp). Without this, a UAV in
% contact with the base would "deliver" at step 0 every picture the base was
% just observed to lack, every plan would look equally good, and the agent
% would stay where it is.
withheld(N,T,0) :- node(N), target(T), not believed(has(N,T)).

#program step(t).

% The others: o(move(V,M),S) as the mission plan says, from now on (and,
% while checking, the agent as its plan says).
o(move(V,M),t-1) :- planned_move(V,M,t-1).

% The agent: at most one move per step, to a neighbour, never across a pair
% found blocked (the future the explanation predicts: a blocked pair stays
% blocked). While checking, no choice is ground at all: every UAV stands at
% one location at each step, and the check is propagation alone.
{ o(move(U,M),t-1) : move_ok(U,M,t-1) } 1 :- me(U), not checking.
:- me(U), o(move(U,M),t-1), h(at(U,L),t-1), blocked(L,M).

#program check(t).

% The reality check of a plan (Reasoner.plan_holds): every picture at the base
% by the step the plan promised.
:- checking, goal_by(t), unfinished(t).

% What the plan predicts the agent will observe, as agent.lp shows it: the
% agent's own locations are its plan, and on the ideal network the model is one
% of the history program too, which reasoning.py keeps to answer the next
% reality checks without a solver call (Reasoner.plan_holds).
#show h(at(V,L),t) : h(at(V,L),t), uav(V).
#show h(in_contact(U,N),t) : h(in_contact(U,N),t), me(U).
#show h(has(N,T),t) : h(has(N,T),t), me(N).
#show h(has(B,T),t) : h(has(B,T),t), base(B).
#show h(down(U),t) : h(down(U),t), me(U).
#show unfinished(t) : unfinished(t).

% Redundant (as in planning.lp): the agent stands at exactly one location at
% each step, which lets the solver conclude "not there" everywhere else as
% soon as it knows "here".
:- me(U), not 1 { h(at(U,L),t) } 1.

% The unreliable network (transfer.lp explains the two hooks): the agent is
% pessimistic about long links and keeps custody of its pictures, so the base
% gets them ahead of now only from a location close enough, and only while
% the agent itself is in contact with it.
withheld(B,T,t) :- lossy_network, t > 0, base(B), me(U), h(at(U,L),t), lossy_spot(L),
                   h(has(U,T),t).
withheld(B,T,t) :- lossy_network, t > 0, base(B), me(U), h(has(U,T),t),
                   not h(in_contact(U,B),t).

% ---------------------------------------------------------------------------
% The objectives, lexicographic (higher priority first):
% 4: as many pictures as possible at the base by the last step ground (last(S));
% 3/2: the mission's objectives, length and staleness (objective/2 gives the
%    order; pictures.lp's unfinished/pending count them step by step, and the
%    steps before now, the same in every plan, are left out);
% 1: among equally good plans, the one with the fewest moves of the agent's own
%    (with two_calls, only in the second call, with fewest_moves on; see base).
#external last(t).
undelivered(T,t) :- last(t), target(T), not delivered(T,t).
#minimize{ 1@4,T,t : undelivered(T,t) }.
#minimize{ 1@P+1,t : unfinished(t), objective(length,P) }.
#minimize{ 1@P+1,T,t : pending(T,t), objective(staleness,P) }.
#minimize{ 1@1,M,t : me(U), o(move(U,M),t-1), not two_calls }.
#minimize{ 1@1,M,t : me(U), o(move(U,M),t-1), two_calls, fewest_moves }.
