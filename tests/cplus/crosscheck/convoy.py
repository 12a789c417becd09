"""convoy.cp by hand: ahead written out over explicit position pairs."""
from common import check
domain = """
car(a;b). lane(l1;l2). place(0..2). time(0..n). step(0..n-1).
1 { lane(C,L,0) : lane(L) } 1 :- car(C).
1 { pos(C,P,0) : place(P) } 1 :- car(C).
lane(C,L,T+1) :- lane(C,L,T), step(T).
{ adv(C,T) } :- car(C), step(T).
:- adv(C,T), pos(C,2,T).
pos(C,P+1,T+1) :- adv(C,T), pos(C,P,T).
pos(C,P,T+1) :- pos(C,P,T), step(T), not adv(C,T).
ahead(C1,C,T) :- lane(C1,L,T), lane(C,L,T), pos(C1,P1,T), pos(C,P,T), P1 > P, C != C1.
#show lane/3. #show pos/3. #show adv/2.
"""
start = ":- not pos(a,0,0). :- not pos(b,0,0). :- not lane(a,l1,0). :- not lane(b,l1,0)."
check("convoy.cp", domain, {
    "0": ("", [0]),
    "1": (":- not ahead(a,b,0).", [0]),
    "2": (":- not ahead(b,a,0). :- not ahead(a,b,1).", [1]),
    "3": (":- not pos(a,0,0). :- not pos(b,1,0). :- not lane(a,l1,0). :- not lane(b,l1,0). :- not ahead(a,b,2).", [2]),
    "4": (start + " :- ahead(a,b,1). :- ahead(b,a,1).", [1]),
    "5": (start + " :- not pos(a,2,n). :- not ahead(a,b,n).", range(0, 6)),
})
