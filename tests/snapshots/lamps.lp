#program base.
% sorts
sort(step,0).
sort(boolean,(true;false)).
sort(thing,(l1;l2;p)).
sort(lamp,(l1;l2)).
sort(plug,(p)).
sort(num,0..2).
#show h/3. #show o/3.
% inertialFluent on(thing)
1 { h(on(X1),V,0) : sort(boolean,V) } 1 :- sort(thing,X1).
% lamps.cp:36:1: caused on(p).
h(on(p),true,0).
% query 0 at lamps.cp:40:3
aux1 :- h(on(l1),true,0).
aux1 :- h(on(l2),true,0).
:- aux1.

#program step(t).
sort(step,t). sort(astep,t-1).
{ h(on(X1),V,t) } :- sort(thing,X1), h(on(X1),V,t-1).
:- sort(thing,X1), #count { V : h(on(X1),V,t), sort(boolean,V) } != 1.
% exogenousAction toggle(lamp)
1 { o(toggle(X1),V,t-1) : sort(boolean,V) } 1 :- sort(lamp,X1).
% noconcurrency
:- #count { toggle(X1),true : o(toggle(X1),true,t-1), sort(lamp,X1) } > 1.
% lamps.cp:34:1: toggle(L) causes on(L) if -on(L).
h(on(L),true,t) :- o(toggle(L),true,t-1), h(on(L),false,t-1), sort(lamp,L).
% lamps.cp:35:1: toggle(L) causes -on(L) if on(L).
h(on(L),false,t) :- o(toggle(L),true,t-1), h(on(L),true,t-1), sort(lamp,L).
% lamps.cp:36:1: caused on(p).
h(on(p),true,t).

#program check(t).
#external query(t).
% query 0 at lamps.cp:39:4
aux2(t) :- h(on(l1),false,t).
aux2(t) :- h(on(l2),false,t).
:- query(t), aux2(t).
