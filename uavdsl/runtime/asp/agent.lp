% agent.lp -- one UAV's view of the world: the paper's history, reality check,
% diagnosis and replanning (docs/agents.md), on top of the planner's domain
% modules motion.lp, network.lp, pictures.lp and aware.lp (uavdsl/compile/asp).
%
% Instance facts: the compiler's (uavdsl.compile.compile_mission, strategy
% "aware"), plus, written by uavdsl/runtime/reasoning.py:
%   me(U)                 this agent's UAV;
%   other(V)              every other UAV;
%   mission_move(V,M,S)   the mission plan moves V to M during step S (what the
%                         agent expects of V until V tells it a plan of its own);
%   horizon(H)            the mission's last step;
%   sharing               the agents tell each other their plans (plan sharing).
%
% The program is the history and nothing after it: reasoning.py grounds
% step(t) and check(t) when the agent observes step t, after the facts of
% what it did before, so the program ends at now. Per step, as the history
% grows:
%   hpd(move(U,M),s)  the move the UAV attempted during s (a fact part of its
%                     own, ground before step(s+1): the agent's own moves in
%                     the history are no choice);
%   observed(s)       obs(F,true|false,s) facts: what the UAV observed at s.
% Nothing after now is ground, so no call searches a future that changes
% nothing about the history: the plans, and the reality check of the current
% plan ahead of now, run on replan.lp, which starts from the state at now that
% a model of this program gives.
%
% Every call of the reasoning functions on the history uses the same ground
% program; the externals below select what it computes (see reasoning.py):
%   explaining(S)  exogenous actions at step S may be hypothesized (explain);
%   last_explained(S)  S is the last step explained (now - 1): where the
%                  diagnosis counts each node's first break and repair;
%   accepted(E,S)  the agent's current explanation: E occurred at S;
%   goal_check(S)  look for a model in which the base lacks a picture at S;
%   locating       a model whose state at now(S) is read back: the reality
%                  check's, and compute_plan's, in which the others move
%                  only where the observations force it (a domain heuristic);
%   now(S)         S is the current step (the believed state is shown);
%   dating         explain's second call: the events of the explanation
%                  found are fixed (pinned(E)), only their dates are chosen;
%   told(V,S), told_from(V,S), told_move(V,M,S)   the plans partners told
%                  (plan sharing, see step(t)).

#program base.

#external locating.
% sharing: the mission shares plans (reasoning.py writes the fact; see step(t)).
#defined sharing/0.

% A radio node that is down from step 0 on: o(break(N),-1), so that even the
% first observation can be explained.
{ o(break(N),-1) } :- node(N), explaining(-1).
#external explaining(-1).
#external accepted(break(N),-1) : node(N).
o(break(N),-1) :- accepted(break(N),-1).
h(down(N),0) :- o(break(N),-1).
% The break at -1 is N's first (broke/2 and the count: step(t) and check(t)).
broke(N,-1) :- o(break(N),-1), explaining(-1).
#external last_explained(-1).
#minimize{ 1@9,break(N),first : broke(N,-1), last_explained(-1) }.

% The events whose dates a diagnosis chooses (a block is dated by the agent's own
% try; lost transfers are counted at their own level, transfer.lp). While
% dating, only the pinned ones may occur, at any step; the diagnosis' #minimize
% at priority 9 still keeps them as few as the first call found.
#external dating.
dated(break(N)) :- node(N).
dated(repair(N)) :- node(N).
dated(aborted(V)) :- other(V).
dated(unpredictable(V)) :- other(V).
#external pinned(E) : dated(E).
:- dating, o(break(N),-1), explaining(-1), not pinned(break(N)).

% What the Python side reads back: occurrences, and the fluents an agent
% observes (to say which observations were unexpected).
#show.
#show o/2.
#show received/2.
#show unfinished/1.

#program step(t).

% ---------------------------------------------------------------------------
% Exogenous actions (the paper's diagnosis). Each either is hypothesized
% (explaining) or belongs to the accepted explanation; none happens otherwise.

% o(break(N),S): radio node N goes down from S+1 (its effect is network.lp's).
{ o(break(N),t-1) } :- node(N), explaining(t-1), not h(down(N),t-1).
% o(repair(N),S): radio node N is up again from S+1.
{ o(repair(N),t-1) } :- node(N), explaining(t-1), h(down(N),t-1).
% o(aborted(V),S): V stops executing the mission plan at S and stays.
{ o(aborted(V),t-1) } :- other(V), explaining(t-1).
% o(unpredictable(V),S): from S on, V moves as it pleases.
% The first call of a diagnosis (not dating) chooses which events occur, and
% for that an onset at the start of the history (step 0) serves as well as
% any later one: a UAV that moves as it pleases from step 0 may also fly the
% mission plan until S, and the diagnosis counts the event, not its date. So
% that call hypothesizes V's onset only at step 0, or, with plan sharing, at
% a step A at which V told a plan (told_from(V,A) ends its unpredictability,
% so an onset after A is no longer covered by one before it). The dating then
% gives the event its latest date, as every other. One soft literal per UAV
% instead of one per step for the core-guided proof: the bench's family of
% 60 runs meets its budget 6 times instead of 9 (2 diagnoses stop instead
% of 5), for about the same solver work; no bundled story changes
% (docs/performance.md, "An onset at step 0").
{ o(unpredictable(V),t-1) } :- other(V), explaining(t-1), dating.
{ o(unpredictable(V),t-1) } :- other(V), explaining(t-1), not dating, t = 1.
{ o(unpredictable(V),t-1) } :- other(V), explaining(t-1), not dating, told_from(V,t-1).

#external explaining(t-1).
#external accepted(break(N),t-1) : node(N).
#external accepted(repair(N),t-1) : node(N).
#external accepted(aborted(V),t-1) : other(V).
#external accepted(unpredictable(V),t-1) : other(V).
o(E,t-1) :- accepted(E,t-1).

% broke(N,S), repaired(N,S): the diagnosis hypothesizes a break (a repair) of
% N at S or before; the count of events (check(t)) reads them.
broke(N,t-1) :- broke(N,t-2).
broke(N,t-1) :- o(break(N),t-1), explaining(t-1).
repaired(N,t-1) :- repaired(N,t-2).
repaired(N,t-1) :- o(repair(N),t-1), explaining(t-1).
#external last_explained(t-1).

% While dating (explain's second call), no event the first call did not find.
:- dating, o(E,t-1), explaining(t-1), dated(E), not pinned(E).

% (The effect of a repair, -h(down(N),S+1), is network.lp's.)
% A node that is up cannot break, a node that is down cannot be repaired.
:- o(break(N),t-1), h(down(N),t-1).
:- o(repair(N),t-1), not h(down(N),t-1).

% ---------------------------------------------------------------------------
% The other UAVs follow the mission plan, unless an exogenous action says
% otherwise: halted(V,S) once V aborted, wild(V,S) once V moved unpredictably.
halted(V,t-1) :- o(aborted(V),t-1).
halted(V,t-1) :- halted(V,t-2), other(V), not told_from(V,t-1).
wild(V,t-1) :- o(unpredictable(V),t-1).
wild(V,t-1) :- wild(V,t-2), other(V), not told_from(V,t-1).

% Plan sharing (the mission's `share plans`; reasoning.py's hear): a partner V
% told its plan made at step A. From A on, until the next plan V told, told(V,S)
% is on and V follows that plan (told_move(V,M,S): its move during S) instead
% of the mission plan;
% told_from(V,A) ends whatever V was believed to do before A (it stopped or
% moved unpredictably: it made a plan since), though V may still abort or turn
% unpredictable after A. Where V was at A is a constraint of the history
% (reasoning.py adds it as a part of its own, like an observation).
% Without sharing (no sharing fact) none of these is ground: the agent expects
% the others to follow the mission plan, and its program holds nothing more.
% A told move is one to a neighbour of where V may be (move_ok), as every move
% of a plan is: V's possible locations already grow by a neighbour a step
% (V may turn unpredictable at any step), so each move a partner can tell is
% ground. Declared for every location instead, the told moves made every
% location possible for every partner from step 1: on the bench's 144
% locations with 4 UAVs, each agent's history had 23% more solver variables
% and took 23% longer to ground and 28% longer to prepare for its first solve
% (docs/performance.md).
#external told(V,t-1) : other(V), sharing.
#external told_from(V,t-1) : other(V), sharing.
#external told_move(V,M,t-1) : other(V), move_ok(V,M,t-1), sharing.

o(move(V,M),t-1) :- mission_move(V,M,t-1), not told(V,t-1), not halted(V,t-1), not wild(V,t-1).
o(move(V,M),t-1) :- told_move(V,M,t-1), told(V,t-1), not halted(V,t-1), not wild(V,t-1).
% A UAV that moves unpredictably makes at most one move per step, anywhere.
% Ground at every step (a UAV may turn unpredictable at any step before now),
% this choice makes every location possible for every other UAV within a few
% steps, and with it the network and picture rules of each location: without
% sharing, 44% of the solver variables and 48% of the rules of an agent's
% history on the bench's 144 locations with 4 UAVs (docs/performance.md).
{ o(move(V,M),t-1) : move_ok(V,M,t-1) } 1 :- wild(V,t-1).
wild_move(V,t-1) :- wild(V,t-1), o(move(V,_),t-1).

% One onset per UAV: aborting or turning unpredictable again changes nothing.
% Except at a step at which V told a plan (told_from): the plan ends what V
% was believed to do before it, so a UAV that does not follow the plan it
% told aborts or turns again, from that very step on (for unpredictable,
% that step is the one onset the first call of a diagnosis hypothesizes
% after a told plan, above).
:- o(aborted(V),t-1), halted(V,t-2), not told_from(V,t-1).
:- o(unpredictable(V),t-1), wild(V,t-2), not told_from(V,t-1).

% ---------------------------------------------------------------------------
% The agent's own moves (the paper's hpd): the move it attempted during t-1
% happened, unless the pair it tried turned out to be blocked (then it stayed,
% which its next observation shows). A stay is the absence of hpd. The hpd
% fact is ground before this step, so the agent stands at one location (two
% while a block may be hypothesized) at each step of its history: no choice.
o(move(U,M),t-1) :- me(U), hpd(move(U,M),t-1), not blocked_try(t-1).

% o(block(L,M),S): the pair L -- M became unusable; hypothesized only for the
% pair that the agent itself tried (others' moves are not observed as tries).
{ o(block(L,M),t-1) } :- me(U), hpd(move(U,M),t-1), h(at(U,L),t-1), explaining(t-1).
#external accepted(block(L,M),t-1) : me(U), hpd(move(U,M),t-1), location(L), neighbour(L,M).
o(block(L,M),t-1) :- accepted(block(L,M),t-1).
blocked_try(t-1) :- o(block(L,M),t-1).
#minimize{ 1@9,block(L,M),t : o(block(L,M),t-1), explaining(t-1) }.

% A blocked pair stays blocked (no unblock is ever hypothesized: a pair the
% agent avoids cannot be observed to have reopened), in both directions.
:- o(block(L,M),S), me(U), o(move(U,M),t-1), h(at(U,L),t-1), S < t-1.
:- o(block(L,M),S), me(U), o(move(U,L),t-1), h(at(U,M),t-1), S < t-1.

% compute_plan's locating call (reasoning.py runs it with clingo's domain
% heuristic; the reality check's does without): the solver decides first that
% the others did not move, so a UAV that moved unpredictably moves in the model
% found only where the observations force it, and stays where it was last seen
% otherwise. The state at now is read from that first model. (Proving the
% fewest such moves with a #minimize took minutes on 144 locations with three
% unpredictable UAVs, for positions no observation tells apart. On the
% reality check, which runs far more often, the heuristic once spent the whole
% conflict budget where the default heuristic finds a model at once.)
#heuristic o(move(V,M),t-1) : move_ok(V,M,t-1), other(V), locating. [1,false]

#program check(t).

% The fluents shown, per step (in check(t), so that steps ground later show theirs).
#show h(at(V,L),t) : h(at(V,L),t), uav(V).
#show h(in_contact(U,N),t) : h(in_contact(U,N),t), me(U).
#show h(has(N,T),t) : h(has(N,T),t), me(N).
#show h(has(B,T),t) : h(has(B,T),t), base(B).
#show h(down(U),t) : h(down(U),t), me(U).

% The believed state at now (now(S) is on only in the locating call): what
% every node holds and which nodes are down, read back by reasoning.py as the
% start of replan.lp (with the UAVs' locations above).
#external now(t).
#show believed(has(N,T)) : h(has(N,T),t), now(t).
#show believed(down(N)) : h(down(N),t), now(t).

#external goal_check(t).
% goal_achieved: is there a model in which some picture is not at the base at S?
:- goal_check(t), not unfinished(t).

% ---------------------------------------------------------------------------
% The diagnosis prefers fewer events, and a UAV that stopped over one that
% moved unpredictably (weights: break 1, repair 1, aborted 1, block 1,
% unpredictable 2).
% Breaks and repairs are counted per node: the first by broke(N,S) or
% repaired(N,S) at the last step explained (last_explained(S)), each further
% one at its own step. The count is the one of every event, but the
% core-guided proof weighs one literal per node and kind instead of one per
% node and step (every node may break at every step): while the solver
% assumes that N does not break at all, N's further breaks are false by
% propagation alone. On the histories of the bench's hardest runs at 144
% locations, solved afresh, the diagnoses need 0.04 to 0.89 times the
% conflicts; no bundled story changes (docs/performance.md, "Breaks counted
% per node"). Aborts, a few literals per step, stay counted per step: counted
% per partner, they changed which of two equally cheap explanations an agent
% of uav_divert meets first with shared plans.
#minimize{ 1@9,break(N),first : broke(N,t-1), last_explained(t-1) }.
#minimize{ 1@9,break(N),t : o(break(N),t-1), explaining(t-1), broke(N,t-2) }.
#minimize{ 1@9,repair(N),first : repaired(N,t-1), last_explained(t-1) }.
#minimize{ 1@9,repair(N),t : o(repair(N),t-1), explaining(t-1), repaired(N,t-2) }.
#minimize{ 1@9,aborted(V),t : o(aborted(V),t-1), explaining(t-1) }.
#minimize{ 2@9,unpredictable(V),t : o(unpredictable(V),t-1), explaining(t-1) }.

% The dates (explain's second call, with dating on): among the explanations
% with the events the first call found, the one in which the world goes as
% planned for as long as the observations allow. Every step up to now at which
% a node is down (h(down(N),S)), or another UAV has aborted or moves
% unpredictably, costs 1. So o(break(N),S), o(aborted(V),S) and
% o(unpredictable(V),S) get the latest S the observations allow, and
% o(repair(N),S) the earliest. The agent assumes that the world went as
% planned until it saw otherwise (as for the others' moves), and the dates no
% longer depend on which of the equally cheap models the solver meets first.
% Why two calls: as one more level below the others, in one call, the dates
% made the diagnoses 1.5x dearer at 100 locations and several of them went
% past 30 s at 144 (docs/performance.md); with the events fixed, only the
% dates are searched.
#minimize{ 1@7,down(N),t : h(down(N),t), explaining(t-1), dating }.
#minimize{ 1@7,halted(V),t : halted(V,t-1), explaining(t-1), dating }.
#minimize{ 1@7,wild(V),t : wild(V,t-1), explaining(t-1), dating }.

% ---------------------------------------------------------------------------
#program observed(s).

% The reality check (the paper's): an observation contradicts the model.
% Every fluent here is fully known to the model (a UAV is somewhere, a node is
% down or not, a picture is held or not), so "not h" is the paper's "-h".
% heed(s) is on unless the agent sets observations of step s aside (to see
% what it expected at s, or when they cannot be explained at all).
#external heed(s).
:- obs(F,true,s), not h(F,s), heed(s).
:- obs(F,false,s), h(F,s), heed(s).
