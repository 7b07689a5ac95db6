% uavdsl instance: mission tiny, strategy aware
% source: <tiny>
% objectives: staleness, length; horizon 6
% modules: motion.lp network.lp pictures.lp aware.lp planning.lp
% run: clingo instance.lp motion.lp network.lp pictures.lp aware.lp planning.lp

% clingo's incremental mode: solve horizons 0..horizon, stop at the first plan
#const imax=7.
% staleness first: every horizon must be tried (see docs/asp.md)
#const imin=7.

% objects
base("Base").
relay("_r").
relay("R2").
target("not").
uav("U1").

% where things are: fixed radio nodes, targets, UAV starts
node_at("Base",(0,0)).
node_at("_r",(0,2)).
node_at("R2",(9,9)).
target_at("not",(2,0)).
start("U1",(0,0)).

% locations, and neighbour pairs (both directions) from move range, link, nofly
location((0,0)).
location((0,1)).
location((0,2)).
location((1,0)).
location((2,0)).
location((9,9)).
neighbour((0,0),(0,1)).
neighbour((0,0),(1,0)).
neighbour((0,1),(0,0)).
neighbour((0,1),(0,2)).
neighbour((0,2),(0,1)).
neighbour((1,0),(0,0)).
neighbour((1,0),(2,0)).
neighbour((2,0),(1,0)).

% no links between UAVs: the mission has one UAV

% components of the fixed network (base and relays), named by their first member
component("Base").
component("R2").
member("Base","Base").
member("_r","Base").
member("R2","R2").
fixed_link("Base","_r").

% which fixed nodes, and so which components, are within radio range of a location
covers("Base",(0,0)).
covers("Base",(0,1)).
covers("Base",(0,2)).
covers("Base",(1,0)).
covers("Base",(2,0)).
covers("R2",(9,9)).
node_covers("Base",(0,0)).
node_covers("_r",(0,0)).
node_covers("Base",(0,1)).
node_covers("_r",(0,1)).
node_covers("Base",(0,2)).
node_covers("_r",(0,2)).
node_covers("Base",(1,0)).
node_covers("Base",(2,0)).
node_covers("R2",(9,9)).

% planning: objective priorities (higher first), length bound, twins
objective(staleness,2).
objective(length,1).
first_objective(staleness).
% tie-break between equally good plans: fewest UAV steps out of contact
tie_break(contact).
length_bound(2).
