% network.lp -- radio links and contact (docs/world-model.md).
%
% Fluents  h(down(N),S): radio node N is down at S (inertial).
%          h(in_contact(U,N),S): UAV U and radio node N are connected by a
%          chain of links at S (defined fluent, closed world:
%          -h(in_contact(U,N),S) otherwise).
% Actions  o(break(N),S) / o(repair(N),S): exogenous; N is down / up from
%          S+1. The planner never generates them; the agents' diagnosis does.
% Instance facts used: node/1 (pictures.lp), uav/1, component/1, member/2,
%   covers/2, node_covers/2, fixed_link/2, and either in_range/2 or x_near/2,
%   y_near/2 and radio_reach/1 (links between UAVs, below).
%
% Speed-up over the paper's rules (same contact relation, see docs/asp.md):
% the base and the relays never move, so the compiler precomputes the
% connected components of their links once (component/1, member/2: a component
% is named by its first member) and, per location, which components and which
% fixed nodes are within radio range of it (covers/2, node_covers/2). While all
% members of a component are up, the whole component is ONE vertex ("unit") of
% the contact graph; only a component with a member down falls back to its
% individual up members and their static links (fixed_link/2). The closure is
% then computed over the few units (UAVs + components) instead of over all
% pairs of radio nodes. In the planner no node is ever down, so the fallback
% rules are never instantiated.

#program base.

% The initial state: nodes observed down at step 0 (agents' histories, the
% paper's obs/3); nodes are up otherwise. The planner has no observations.
#defined obs/3.
% The facts of the encoding of UAV-to-UAV links that the compiler did not choose.
#defined in_range/2.
#defined x_near/2.
#defined y_near/2.
#defined radio_reach/1.
h(down(N),0) :- obs(down(N),true,0), node(N).

#program step(t).

% Breaking a radio: down from the next step on.
h(down(N),t) :- o(break(N),t-1), node(N).
% Repairing a radio (exogenous, the language's "repair" event): up from the next step on.
-h(down(N),t) :- o(repair(N),t-1), node(N).
% Inertia of down.
h(down(N),t) :- h(down(N),t-1), not -h(down(N),t).

#program check(t).

% A component is broken at S when one of its members is down.
broken(C,t) :- member(N,C), h(down(N),t).

% unit(X,S): a vertex of the contact graph at S -- an intact component,
% an up member of a broken component, or an up UAV.
unit(C,t) :- component(C), not broken(C,t).
unit(N,t) :- member(N,C), broken(C,t), not h(down(N),t).
unit(U,t) :- uav(U), not h(down(U),t).

% unit_of(N,X,S): up node N is represented by unit X at S.
unit_of(N,C,t) :- member(N,C), component(C), not broken(C,t).
unit_of(N,N,t) :- member(N,C), broken(C,t), not h(down(N),t).
unit_of(U,U,t) :- uav(U), unit(U,t).

% linked(X,Y,S): units X and Y are linked at S (squared distance within the
% squared radio range, both up). Fixed-to-fixed links inside an intact
% component are already folded into the component.
%
% Between two UAVs, in one of two encodings; the compiler writes the facts of
% the one that grounds fewer rules for the mission (uavdsl/compile/compiler.py).
% By location pairs (in_range/2): near(U,L,S), location L is within radio
% range of up UAV U at S, and V is linked to U when it stands at such an L.
near(U,L,t) :- uav(U), unit(U,t), h(at(U,M),t), in_range(M,L).
linked(U,V,t) :- near(U,L,t), uav(V), unit(V,t), h(at(V,L),t), U < V.
% By offsets (x_near/2, y_near/2, radio_reach/1): a UAV stands at one location
% per step, so it has one x and one y; dx(U,V,D,S) is the offset of their x
% when it is within the radio range (dy likewise), and the two offsets decide
% the squared distance. On a lattice this is a rule per pair of close x values
% instead of per pair of close locations: at 900 locations, more than half of
% the planner's ground rules were near/3.
ux(U,X,t) :- uav(U), unit(U,t), h(at(U,(X,_)),t).
uy(U,Y,t) :- uav(U), unit(U,t), h(at(U,(_,Y)),t).
dx(U,V,X1-X2,t) :- ux(U,X1,t), x_near(X1,X2), ux(V,X2,t), U < V.
dy(U,V,Y1-Y2,t) :- uy(U,Y1,t), y_near(Y1,Y2), uy(V,Y2,t), U < V.
linked(U,V,t) :- dx(U,V,DX,t), dy(U,V,DY,t), radio_reach(R2), DX*DX + DY*DY <= R2.
linked(U,C,t) :- uav(U), unit(U,t), h(at(U,L),t), covers(C,L), component(C), not broken(C,t).
linked(U,N,t) :- uav(U), unit(U,t), h(at(U,L),t), node_covers(N,L),
                 member(N,C), broken(C,t), unit(N,t).
linked(N,M,t) :- fixed_link(N,M), member(N,C), broken(C,t), unit(N,t), unit(M,t).

adjacent(X,Y,t) :- linked(X,Y,t).
adjacent(Y,X,t) :- linked(X,Y,t).

% reach(X,Y,S): the paper's recursive in_contact, over units.
reach(X,X,t) :- unit(X,t).
reach(X,Z,t) :- reach(X,Y,t), adjacent(Y,Z,t).

% in_contact of a UAV with a radio node: their units are connected. Only a
% UAV's contacts are ever read (its observations, the tie-break of
% planning.lp, the agents' custody of pictures); the sharing of pictures uses
% reach/3 directly. Between two fixed nodes the fluent would be a rule per
% pair of them and step (at 900 locations, 44 fixed nodes: 1 892 pairs, against
% 138 with a UAV on one side).
h(in_contact(U,N),t) :- uav(U), unit_of(U,X,t), unit_of(N,Y,t), U != N, reach(X,Y,t).
% Closed world: a UAV not shown to be in contact with a node is not.
-h(in_contact(U,N),t) :- uav(U), node(N), U != N, not h(in_contact(U,N),t).
