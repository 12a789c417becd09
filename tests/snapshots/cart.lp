#program base.
% sorts
sort(step,0).
sort(boolean,(true;false)).
sort(place,0..6).
sort(speed,-2..2).
#show h/3. #show o/3.
% simpleFluent pos
1 { h(pos,V,0) : sort(place,V) } 1.
% inertialFluent vel
1 { h(vel,V,0) : sort(speed,V) } 1.
% query 0 at cart.cp:42:40
aux2 :- not h(pos,0,0).
aux2 :- not h(vel,0,0).
:- aux2.

#program step(t).
sort(step,t). sort(astep,t-1).
:- #count { V : h(pos,V,t), sort(place,V) } != 1.
{ h(vel,V,t) } :- h(vel,V,t-1).
:- #count { V : h(vel,V,t), sort(speed,V) } != 1.
% exogenousAction push
1 { o(push,V,t-1) : sort(boolean,V) } 1.
% exogenousAction brake
1 { o(brake,V,t-1) : sort(boolean,V) } 1.
% cart.cp:33:1: push causes vel = V+2 if vel = V.
h(vel,(V+2),t) :- o(push,true,t-1), h(vel,V,t-1), sort(speed,(V+2)), sort(speed,V).
% cart.cp:34:1: brake causes vel = V-2 if vel = V.
h(vel,(V-2),t) :- o(brake,true,t-1), h(vel,V,t-1), sort(speed,(V-2)), sort(speed,V).
% cart.cp:35:1: nonexecutable push if vel = V where V+2 > 2.
 :- o(push,true,t-1), h(vel,V,t-1), (V+2) > 2, sort(speed,V).
% cart.cp:36:1: nonexecutable brake if vel = V where V-2 < -2.
 :- o(brake,true,t-1), h(vel,V,t-1), (V-2) < -2, sort(speed,V).
% cart.cp:37:1: nonexecutable push & brake.
 :- o(push,true,t-1), o(brake,true,t-1).
% cart.cp:39:1: caused pos = P+((V+V1)//2) if vel = V1 after vel = V & pos = P where P+((V+V1)//2) >= 0 & P+((V+V1)/…
aux1(F'1,t-1) :- h(vel,V,t-1), h(vel,V1,t), sort(speed,V), sort(speed,V1), F'1 = ((V+V1)/2).
h(pos,(P+F'1),t) :- aux1(F'1,t-1), h(pos,P,t-1), sort(place,(P+F'1)), (P+F'1) >= 0, (P+F'1) <= 6, sort(place,P).

#program check(t).
#external query(t).
% query 0 at cart.cp:42:4
aux3(t) :- not h(pos,6,t).
aux3(t) :- not h(vel,0,t).
:- query(t), aux3(t).
