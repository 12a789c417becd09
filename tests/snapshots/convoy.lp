#program base.
% sorts
sort(step,0).
sort(boolean,(true;false)).
sort(car,(a;b)).
sort(lane,(l1;l2)).
sort(place,0..2).
#show h/3. #show o/3.
% inertialFluent lane(car)
1 { h(lane(X1),V,0) : sort(lane,V) } 1 :- sort(car,X1).
% inertialFluent pos(car)
1 { h(pos(X1),V,0) : sort(place,V) } 1 :- sort(car,X1).
% sdFluent ahead(car,car)
:- sort(car,X1), sort(car,X2), #count { V : h(ahead(X1,X2),V,0), sort(boolean,V) } != 1.
% convoy.cp:39:1: caused ahead(C1,C) if lane(C1)=lane(C) & pos(C1) > pos(C) where C\=C1.
aux7(C1,Q'6,0) :- h(pos(C1),Q'5,0), Q'5 > Q'6, sort(place,Q'5), sort(place,Q'6).
h(ahead(C1,C),true,0) :- h(lane(C),Q'2,0), h(lane(C1),Q'2,0), aux7(C1,Q'6,0), h(pos(C),Q'6,0), C != C1, sort(car,C), sort(car,C1), sort(lane,Q'2), sort(place,Q'6).
% convoy.cp:40:1: default -ahead(C1,C).
{ h(ahead(C1,C),false,0) } :- sort(car,C), sort(car,C1).

#program step(t).
sort(step,t). sort(astep,t-1).
{ h(lane(X1),V,t) } :- sort(car,X1), h(lane(X1),V,t-1).
:- sort(car,X1), #count { V : h(lane(X1),V,t), sort(lane,V) } != 1.
{ h(pos(X1),V,t) } :- sort(car,X1), h(pos(X1),V,t-1).
:- sort(car,X1), #count { V : h(pos(X1),V,t), sort(place,V) } != 1.
:- sort(car,X1), sort(car,X2), #count { V : h(ahead(X1,X2),V,t), sort(boolean,V) } != 1.
% exogenousAction adv(car)
1 { o(adv(X1),V,t-1) : sort(boolean,V) } 1 :- sort(car,X1).
% convoy.cp:36:1: adv(C) causes pos(C)=P+1 if pos(C)=P where P < 2.
h(pos(C),(P+1),t) :- o(adv(C),true,t-1), h(pos(C),P,t-1), sort(place,(P+1)), P < 2, sort(car,C), sort(place,P).
% convoy.cp:37:1: nonexecutable adv(C) if pos(C)=2.
 :- o(adv(C),true,t-1), h(pos(C),2,t-1), sort(car,C).
% convoy.cp:39:1: caused ahead(C1,C) if lane(C1)=lane(C) & pos(C1) > pos(C) where C\=C1.
aux14(C1,Q'13,t) :- h(pos(C1),Q'12,t), Q'12 > Q'13, sort(place,Q'12), sort(place,Q'13).
h(ahead(C1,C),true,t) :- h(lane(C),Q'9,t), h(lane(C1),Q'9,t), aux14(C1,Q'13,t), h(pos(C),Q'13,t), C != C1, sort(car,C), sort(car,C1), sort(place,Q'13), sort(lane,Q'9).
% convoy.cp:40:1: default -ahead(C1,C).
{ h(ahead(C1,C),false,t) } :- sort(car,C), sort(car,C1).

#program check(t).
#external query(t).
% query 0 at convoy.cp:42:4
