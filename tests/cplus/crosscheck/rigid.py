"""rigid.cp by hand: home and size are free (exogenous) with one value for the whole history;
big is false (its only cause is the default), so the atom big never holds."""
from common import check
domain = """
place(a;b). size(0..2). time(0..n).
1 { home(P,T) : place(P) } 1 :- time(T).
1 { sz(S,T) : size(S) } 1 :- time(T).
:- home(P,T), time(T+1), not home(P,T+1).
:- sz(S,T), time(T+1), not sz(S,T+1).
#show big : big. #show home(P) : home(P,0). #show sz(S) : sz(S,0).
"""
check("rigid.cp", domain, {
    "0": ("", [1]),
    "1": (":- not home(a,0). :- not sz(2,n).", [1]),
    "2": (":- sz(S,0), sz(S,1).", [1]),
    "3": (":- not big.", [0]),
})
