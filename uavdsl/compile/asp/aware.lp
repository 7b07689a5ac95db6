% aware.lp -- strategy "aware" (docs/world-model.md): the real network model.
% Pictures are shared within contact groups as computed by network.lp: each
% unit (a UAV, an intact relay component, an up node of a broken component) is
% a pool, and pools share when their units are in contact.

#program check(t).

pool(N,X,t) :- unit_of(N,X,t).
share(X,Y,t) :- reach(X,Y,t).
