"""tokens.cp by hand: a moving token goes one position right; tokens never share a position."""
from common import check
domain = """
pos(0..3). tok(t1;t2). time(0..n). step(0..n-1).
1 { loc(X,K,0) : pos(K) } 1 :- tok(X).
{ move(X,T) } :- tok(X), step(T).
:- move(X,T), loc(X,3,T).
:- move(t1,T), move(t2,T).
loc(X,K+1,T+1) :- move(X,T), loc(X,K,T), K < 3.
loc(X,K,T+1) :- loc(X,K,T), step(T), not move(X,T).
:- loc(t1,K,T), loc(t2,K,T).
#show loc/3. #show move/2.
"""
check("tokens.cp", domain, {
    "0": (":- loc(t1,K,0), K < 2. :- loc(X,0,0).", [0]),
    "1": (":- loc(t1,0,0), not loc(t2,1,0). :- loc(t2,3,0), not loc(t1,2,0). :- loc(t1,2,0), not loc(t2,3,0)."
          ":- not loc(t1,0,0), not loc(t1,2,0).", [0]),
    "far": (":- not loc(t1,0,0). :- not loc(t2,1,0). :- not loc(t1,2,n). :- not loc(t2,3,n).", range(1, 11)),
    "3": (":- not loc(t1,0,0). :- not loc(t2,2,0). :- not move(t1,n-1). :- loc(t2,K,0), not loc(t2,K,n).", [2]),
    "4": (":- loc(t1,K1,0), loc(t2,K2,0), K2 <= K1.", [0]),
    "5": (":- loc(t1,0,0), not loc(t2,1,0). :- loc(t2,3,0), not loc(t1,2,0). :- loc(t1,2,0), not loc(t2,3,0)."
          ":- not loc(t1,0,0), not loc(t1,2,0).", [0]),
})
