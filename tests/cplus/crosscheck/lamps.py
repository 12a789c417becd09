"""lamps.cp by hand: the next on(L) is the previous one xor toggle(L); on(p) always holds."""
from common import check
domain = """
lamp(l1;l2). time(0..n). step(0..n-1).
{ on(L,T) } :- lamp(L), time(T).
on(p,T) :- time(T).
{ toggle(L,T) } :- lamp(L), step(T).
:- step(T), 2 { toggle(L,T) : lamp(L) }.
:- lamp(L), step(T), on(L,T+1), on(L,T), toggle(L,T).
:- lamp(L), step(T), on(L,T+1), not on(L,T), not toggle(L,T).
:- lamp(L), step(T), not on(L,T+1), on(L,T), not toggle(L,T).
:- lamp(L), step(T), not on(L,T+1), not on(L,T), toggle(L,T).
#show on/2. #show toggle/2.
"""
both = ":- on(l1,0). :- on(l2,0). :- not on(l1,n). :- not on(l2,n)."
check("lamps.cp", domain, {
    "0": (both, [2]),
    "1": (both, [1]),
    "reach": (both, range(0, 6)),
    "3": (":- not on(l1,1).", [1]),
})
