#program base.
% sorts
sort(step,0).
sort(boolean,(true;false)).
sort(place,(a;b)).
sort(box,(x;y)).
sort(with_none(place),X) :- sort(place,X). sort(with_none(place),none).
sort(with_none(box),X) :- sort(box,X). sort(with_none(box),none).
#show h/3. #show o/3. #show r/2.
% inertialFluent at(box)
1 { h(at(X1),V,0) : sort(place,V) } 1 :- sort(box,X1).
% simpleFluent last
1 { h(last,V,0) : sort(with_none(box),V) } 1.
% sdFluent together
:- #count { V : h(together,V,0), sort(boolean,V) } != 1.
% rigid home
:- #count { V : r(home,V), sort(place,V) } != 1.
% rigid fragile(box)
:- sort(box,X1), #count { V : r(fragile(X1),V), sort(boolean,V) } != 1.
% delivery.cp:43:1: caused together if at(x)=at(y).
h(together,true,0) :- h(at(y),Q'6,0), h(at(x),Q'6,0), sort(place,Q'6).
% delivery.cp:44:1: default -together.
{ h(together,false,0) }.
% delivery.cp:45:1: exogenous home.
{ r(home,V'1) } :- sort(place,V'1).
% delivery.cp:46:1: exogenous fragile(X).
{ r(fragile(X),V'2) } :- sort(boolean,V'2), sort(box,X).
% query 0 at delivery.cp:49:3
aux9 :- not h(at(x),a,0).
aux9 :- not h(at(y),a,0).
aux9 :- not r(home,b).
aux9 :- r(fragile(x),true).
aux9 :- r(fragile(y),true).
:- aux9.

#program step(t).
sort(step,t). sort(astep,t-1).
{ h(at(X1),V,t) } :- sort(box,X1), h(at(X1),V,t-1).
:- sort(box,X1), #count { V : h(at(X1),V,t), sort(place,V) } != 1.
:- #count { V : h(last,V,t), sort(with_none(box),V) } != 1.
:- #count { V : h(together,V,t), sort(boolean,V) } != 1.
% exogenousAction carry(box)
1 { o(carry(X1),V,t-1) : sort(boolean,V) } 1 :- sort(box,X1).
% attribute dest(box)
1 { o(dest(X1),V,t-1) : sort(with_none(place),V) } 1 :- sort(box,X1).
:- sort(box,X1), o(dest(X1),none,t-1), o(carry(X1),true,t-1).
:- sort(box,X1), o(dest(X1),V,t-1), V != none, o(carry(X1),false,t-1).
% delivery.cp:36:1: carry(X) causes at(X)=P if dest(X)=P.
h(at(X),P,t) :- o(carry(X),true,t-1), o(dest(X),P,t-1), sort(place,P), sort(box,X).
% delivery.cp:37:1: nonexecutable carry(X) if at(X)=P & dest(X)=P.
 :- o(carry(X),true,t-1), h(at(X),P,t-1), o(dest(X),P,t-1), sort(place,P), sort(box,X).
% delivery.cp:38:1: nonexecutable carry(X) & carry(X1) where X @< X1.
 :- o(carry(X),true,t-1), o(carry(X1),true,t-1), X < X1, sort(box,X), sort(box,X1).
% delivery.cp:39:1: always carry(X) ->> at(X)\=home.
 :- o(carry(X),true,t-1), r(home,Q'2), h(at(X),Q'2,t-1), sort(place,Q'2), sort(box,X).
% delivery.cp:40:1: constraint at(X)\=home after fragile(X) & carry(X).
 :- r(fragile(X),true), o(carry(X),true,t-1), r(home,Q'4), h(at(X),Q'4,t), sort(place,Q'4), sort(box,X).
% delivery.cp:41:1: caused last=X after carry(X).
h(last,X,t) :- o(carry(X),true,t-1), sort(box,X).
% delivery.cp:42:1: caused last=none after -carry(x) & -carry(y).
h(last,none,t) :- o(carry(x),false,t-1), o(carry(y),false,t-1).
% delivery.cp:43:1: caused together if at(x)=at(y).
h(together,true,t) :- h(at(y),Q'8,t), h(at(x),Q'8,t), sort(place,Q'8).
% delivery.cp:44:1: default -together.
{ h(together,false,t) }.

#program check(t).
#external query(t).
% query 0 at delivery.cp:48:4
aux10(t) :- not h(at(x),b,t).
aux10(t) :- not h(at(y),a,t).
:- query(t), aux10(t).
