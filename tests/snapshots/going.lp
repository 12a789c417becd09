#program base.
% sorts
sort(step,0).
sort(boolean,(true;false)).
sort(object,(jack;car)).
sort(location,(home;work)).
#show h/3. #show o/3.
% inertialFluent loc(object)
1 { h(loc(X1),V,0) : sort(location,V) } 1 :- sort(object,X1).
% query 0 at going:25:1
:- not h(loc(jack),home,0).

#program step(t).
sort(step,t). sort(astep,t-1).
{ h(loc(X1),V,t) } :- sort(object,X1), h(loc(X1),V,t-1).
:- sort(object,X1), #count { V : h(loc(X1),V,t), sort(location,V) } != 1.
% exogenousAction go(location)
1 { o(go(X1),V,t-1) : sort(boolean,V) } 1 :- sort(location,X1).
% going:17:1: go(L) causes loc(jack)=L.
h(loc(jack),L,t) :- o(go(L),true,t-1), sort(location,L).
% going:18:1: go(L) may cause loc(car)=L if loc(car)=loc(jack).
{ h(loc(car),L,t) } :- o(go(L),true,t-1), h(loc(jack),Q'2,t-1), h(loc(car),Q'2,t-1), sort(location,L), sort(location,Q'2).
% going:19:1: nonexecutable go(L) if loc(jack)=L.
 :- o(go(L),true,t-1), h(loc(jack),L,t-1), sort(location,L).

#program check(t).
#external query(t).
% query 0 at going:22:4
:- query(t), not h(loc(jack),work,t).
