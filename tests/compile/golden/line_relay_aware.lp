% uavdsl instance: mission tiny, strategy aware
% source: <tiny>
% objectives: length, staleness; horizon 8
% modules: motion.lp network.lp pictures.lp aware.lp planning.lp
% run: clingo instance.lp motion.lp network.lp pictures.lp aware.lp planning.lp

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

% UAV-to-UAV links by offsets: x (and y) values within radio range of each other
radio_reach(1).
x_near(0,0).
x_near(0,1).
x_near(1,0).
x_near(1,1).
x_near(1,2).
x_near(2,1).
x_near(2,2).
x_near(2,3).
x_near(3,2).
x_near(3,3).
x_near(3,4).
x_near(4,3).
x_near(4,4).
y_near(0,0).

% components of the fixed network (base and relays), named by their first member
component(hb).
member(hb,hb).
member(r1,hb).
fixed_link(hb,r1).

% which fixed nodes, and so which components, are within radio range of a location
covers(hb,(0,0)).
covers(hb,(1,0)).
covers(hb,(2,0)).
node_covers(hb,(0,0)).
node_covers(r1,(0,0)).
node_covers(hb,(1,0)).
node_covers(r1,(1,0)).
node_covers(r1,(2,0)).

% planning: objective priorities (higher first), length bound, twins
objective(length,2).
objective(staleness,1).
first_objective(length).
% tie-break between equally good plans: fewest UAV steps out of contact
tie_break(contact).
length_bound(4).
twin(u1,u2).
% rank of each location in coordinate order, to order the paths of twins
rank((0,0),0).
rank((1,0),1).
rank((2,0),2).
rank((3,0),3).
rank((4,0),4).
