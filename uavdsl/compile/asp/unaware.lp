% unaware.lp -- strategy "unaware" (docs/world-model.md): the planner ignores the
% network ("fly back home"). The base gets a picture only from a UAV that holds
% it and stands at the base's location; UAVs never share with each other and
% relays play no part. No network module is loaded.

#program base.

% home(L): the base's location.
home(L) :- base(B), node_at(B,L).

#program check(t).

pool(B,B,t) :- base(B).
pool(U,B,t) :- uav(U), h(at(U,L),t), home(L), base(B).
share(B,B,t) :- base(B).
