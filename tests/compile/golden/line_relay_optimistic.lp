% uavdsl instance: mission tiny, strategy optimistic
% source: <tiny>
% objectives: length, staleness; horizon 8
% modules: motion.lp pictures.lp optimistic.lp planning.lp
% run: clingo instance.lp motion.lp pictures.lp optimistic.lp planning.lp

% clingo's incremental mode: solve horizons 0..horizon, stop at the first plan
#const imax=9.

% objects
base(hb).
relay(r1).
target(t1).
uav(u1).
uav(u2).

% where things are: fixed radio nodes, targets, UAV starts
node_at(hb,(0,0)).
node_at(r1,(1,0)).
target_at(t1,(4,0)).
start(u1,(0,0)).
start(u2,(0,0)).

% locations, and neighbour pairs (both directions) from move range, link, nofly
location((0,0)).
location((1,0)).
location((2,0)).
location((3,0)).
location((4,0)).
neighbour((0,0),(1,0)).
neighbour((1,0),(0,0)).
neighbour((1,0),(2,0)).
neighbour((2,0),(1,0)).
neighbour((2,0),(3,0)).
neighbour((3,0),(2,0)).
neighbour((3,0),(4,0)).
neighbour((4,0),(3,0)).

% planning: objective priorities (higher first), length bound, twins
objective(length,2).
objective(staleness,1).
first_objective(length).
length_bound(4).
twin(u1,u2).
% rank of each location in coordinate order, to order the paths of twins
rank((0,0),0).
rank((1,0),1).
rank((2,0),2).
rank((3,0),3).
rank((4,0),4).
