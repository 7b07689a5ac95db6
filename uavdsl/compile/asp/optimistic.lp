% optimistic.lp -- strategy "optimistic" (spec section 4): the paper's
% "network constantly available" plan. Every radio node is always in contact
% with every other, so all nodes form one pool; no network module is loaded.

#program check(t).

pool(N,everyone,t) :- node(N).
share(everyone,everyone,t).
