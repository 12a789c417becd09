"""counter.cp by hand: the next level is the level plus the #sum of the contributions."""
from common import check
domain = """
amount(0..4). time(0..n). step(0..n-1).
1 { level(V,0) : amount(V) } 1.
{ put(1,T); put(2,T); bonus(T); take(T) } :- step(T).
sum(T,S) :- step(T), S = #sum{ 1,p1 : put(1,T); 2,p2 : put(2,T); 1,b : bonus(T); -1,t : take(T) }.
level(V+S,T+1) :- level(V,T), sum(T,S).
:- level(V,T), not amount(V).
:- take(T), level(V,T), V \\ 2 = 1.
:- level(V,T), |V-2| / 2 = 1.
#show level/2. #show put/2. #show bonus/1. #show take/1.
"""
check("counter.cp", domain, {
    "0": (":- not level(1,0). :- not level(3,1).", [1]),
    "1": (":- not level(2,0). :- not level(2,1).", [1]),
    "2": (":- not level(2,0). :- not level(1,n).", range(1, 4)),
    "3": (":- not level(3,0). :- not level(1,n).", range(1, 4)),
})
