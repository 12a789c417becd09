"""static_nonexec.cp by hand: every action value a free choice, every nonexecutable law a constraint."""
from common import check
domain = """
coin(1..4). amount(0..6). time(0..n). step(0..n-1).
1 { total(V,0) : amount(V) } 1.
{ drop(C,T) : coin(C) } :- step(T).
1 { pay(A,T) : amount(A); pay(none,T) } 1 :- step(T).
:- drop(C,T), C \\ 2 = 0.
:- not drop(3,T), step(T).
:- pay(A,T), amount(A), A > 3.
:- pay(0,T).
:- drop(C,T), pay(A,T), amount(A), A < 2.
total(A,T+1) :- pay(A,T), amount(A).
total(V,T+1) :- total(V,T), pay(none,T).
#show total/2. #show drop/2. #show pay/2.
"""
check("static_nonexec.cp", domain, {
    "0": (":- not total(0,0).", [1]),
    "1": (":- not total(0,0). :- not total(6,n).", range(0, 4)),
    "2": (":- not total(0,0). :- not total(4,n).", range(0, 4)),
    "3": (":- not total(0,0). :- not total(2,1). :- not total(3,2).", [2]),
    "4": (":- not total(0,0). :- not total(1,1).", [1]),
})
