"""bounded.cp by hand: min and max written with comparisons, not arithmetic tricks."""
from common import check
domain = """
amount(0..4). time(0..n). step(0..n-1).
1 { level(V,0) : amount(V) } 1.
{ up(X,T) : amount(X) } :- step(T).
{ down(X,T) : amount(X) } :- step(T).
caused(Z,T+1) :- up(X,T), level(Y,T), Z = Y+X, Z <= 4.
caused(4,T+1) :- up(X,T), level(Y,T), Y+X > 4.
caused(Z,T+1) :- down(X,T), level(Y,T), Z = Y-X, Z >= 0.
caused(0,T+1) :- down(X,T), level(Y,T), Y-X < 0.
level(V,T) :- caused(V,T).
level(V,T+1) :- level(V,T), step(T), not other(V,T+1).
other(V,T) :- caused(W,T), amount(V), W != V.
:- level(V,T), level(W,T), V < W.
#show level/2. #show up/2. #show down/2.
"""
check("bounded.cp", domain, {
    "0": ("", [0]),
    "1": (":- not level(3,0). :- not level(4,1).", [1]),
    "2": (":- not level(1,0). :- not level(0,1).", [1]),
    "3": (":- not level(4,0). :- not level(4,1).", [1]),
})
