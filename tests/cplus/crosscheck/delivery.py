"""delivery.cp by hand: a carried box moves to its destination, others stay."""
from common import check
domain = """
place(a;b). box(x;y). time(0..n). step(0..n-1).
1 { at(X,P,0) : place(P) } 1 :- box(X).
1 { home(P) : place(P) } 1.
{ fragile(X) } :- box(X).
{ carry(X,T) } :- box(X), step(T).
1 { dest(X,P,T) : place(P) } 1 :- carry(X,T).
at(X,P,T+1) :- dest(X,P,T).
at(X,P,T+1) :- at(X,P,T), step(T), not carry(X,T).
:- carry(X,T), at(X,P,T), dest(X,P,T).
:- carry(x,T), carry(y,T).
:- carry(X,T), at(X,P,T), home(P).
:- fragile(X), carry(X,T), at(X,P,T+1), home(P).
1 { last(X,0) : box(X); last(none,0) } 1.
last(X,T+1) :- carry(X,T).
last(none,T+1) :- step(T), not carry(x,T), not carry(y,T).
together(T) :- at(x,P,T), at(y,P,T).
#show at/3. #show home/1. #show fragile/1. #show carry/2. #show dest/3. #show last/2. #show together/1.
"""
check("delivery.cp", domain, {
    "0": (":- not at(x,a,0). :- not at(y,a,0). :- not home(b). :- fragile(x). :- fragile(y). :- not at(x,b,n). :- not at(y,a,n).", [1]),
    "1": (":- not home(a). :- not at(x,a,0). :- not at(x,b,1).", [1]),
    "frag": (":- not at(x,a,0). :- not at(y,b,0). :- not home(b). :- not fragile(x). :- not at(x,b,n).", [1]),
    "3": (":- not at(x,a,0). :- not at(y,b,0). :- not home(a).", [1]),
})
