"""stamps.cp by hand: at is one location per state, go(L) at most one per step and only to
another location, which it then is; a stamp outside 0..n makes its formula false."""
from common import check
domain = """
loc(a;b;c). time(0..n). step(0..n-1). stepnum(0..3).
1 { at(L,T) : loc(L) } 1 :- time(T).
{ go(L,T) : loc(L) } 1 :- step(T).
:- go(L,T), at(L,T).
:- go(L,T), not at(L,T+1).
:- step(T), at(L,T+1), not at(L,T), not go(L,T).
:- not at(b,0).
#show at/2. #show go/2.
"""
check("stamps.cp", domain, {
    "0": (":- n < 1. :- at(a,n-1).", range(0, 3)),
    "1": (":- n < 1. :- go(a,n-1).", range(0, 3)),
    "2": (":- stepnum(T), T > n. :- stepnum(T), at(a,T).", range(0, 4)),
    "3": (":- not at(c,T) : stepnum(T), time(T).", range(0, 4)),
    "4": (":- at(a,T), stepnum(T).", range(0, 4)),
})
