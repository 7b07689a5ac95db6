% uavdsl instance: mission tiny, strategy unaware
% source: <tiny>
% objectives: staleness, length; horizon 6
% modules: motion.lp pictures.lp unaware.lp planning.lp
% run: clingo instance.lp motion.lp pictures.lp unaware.lp planning.lp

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

% planning: objective priorities (higher first), length bound, twins
objective(staleness,2).
objective(length,1).
first_objective(staleness).
length_bound(4).
