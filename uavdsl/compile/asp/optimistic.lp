% optimistic.lp -- strategy "optimistic" (docs/world-model.md): the paper's
% "network constantly available" plan. Every radio node is always in contact
% with every other, so all nodes form one pool; no network module is loaded.

#program check(t).

pool(N,everyone,t) :- node(N).
share(everyone,everyone,t).
