#program base.
% sorts
sort(step,0).
sort(boolean,(true;false)).
sort(dog,(rex;fido)).
#show h/3. #show o/3.
% simpleFluent fed(dog)
1 { h(fed(X1),V,0) : sort(boolean,V) } 1 :- sort(dog,X1).
% inertialFluent wet(dog)
1 { h(wet(X1),V,0) : sort(boolean,V) } 1 :- sort(dog,X1).
% query 0 at dogs.cp:42:3
aux1 :- h(fed(rex),true,0).
aux1 :- h(fed(fido),true,0).
aux1 :- h(wet(rex),true,0).
aux1 :- h(wet(fido),true,0).
:- aux1.

#program step(t).
sort(step,t). sort(astep,t-1).
:- sort(dog,X1), #count { V : h(fed(X1),V,t), sort(boolean,V) } != 1.
{ h(wet(X1),V,t) } :- sort(dog,X1), h(wet(X1),V,t-1).
:- sort(dog,X1), #count { V : h(wet(X1),V,t), sort(boolean,V) } != 1.
% exogenousAction feed(dog)
1 { o(feed(X1),V,t-1) : sort(boolean,V) } 1 :- sort(dog,X1).
% action rain
:- #count { V : o(rain,V,t-1), sort(boolean,V) } != 1.
% action bark(dog)
:- sort(dog,X1), #count { V : o(bark(X1),V,t-1), sort(boolean,V) } != 1.
% abAction broken
{ o(broken,false,t-1) }.
:- #count { V : o(broken,V,t-1), sort(boolean,V) } != 1.
% dogs.cp:33:1: inertial fed(D).
{ h(fed(D),V'1,t) } :- h(fed(D),V'1,t-1), sort(dog,D), sort(boolean,V'1).
% dogs.cp:34:1: exogenous rain.
{ o(rain,V'2,t-1) } :- sort(boolean,V'2).
% dogs.cp:35:1: feed(D) causes fed(D) unless broken.
h(fed(D),true,t) :- o(feed(D),true,t-1), o(broken,false,t-1), sort(dog,D).
% dogs.cp:36:1: caused broken if feed(rex) & feed(fido).
o(broken,true,t-1) :- o(feed(rex),true,t-1), o(feed(fido),true,t-1).
% dogs.cp:37:1: rain may cause wet(D).
{ h(wet(D),true,t) } :- o(rain,true,t-1), sort(dog,D).
% dogs.cp:38:1: default -bark(D).
{ o(bark(D),false,t-1) } :- sort(dog,D).
% dogs.cp:39:1: possibly caused bark(D) if -fed(D).
{ o(bark(D),true,t-1) } :- h(fed(D),false,t-1), sort(dog,D).

#program check(t).
#external query(t).
% query 0 at dogs.cp:41:4
aux2(t) :- h(fed(rex),false,1).
aux2(t) :- h(fed(fido),false,1).
:- query(t), aux2(t).
:- query(t), t < 1.
