"""library/main.cp by hand: a full slot holds an item, an empty one none; only item 1 is good."""
from common import check
domain = """
idx(1..2). slot(s(I)) :- idx(I). good(1). time(0..n). step(0..n-1).
{ full(S,0) } :- slot(S).
1 { item(S,I,0) : idx(I) } 1 :- full(S,0).
{ fill(S,T) } :- slot(S), step(T).
:- step(T), 2 { fill(S,T) : slot(S) }.
:- fill(S,T), full(S,T).
full(S,T+1) :- fill(S,T).
full(S,T+1) :- full(S,T), step(T).
item(s(I),I,T+1) :- fill(s(I),T), good(I).
item(S,I,T+1) :- item(S,I,T), step(T).
hasitem(S,T) :- item(S,_,T).
:- full(S,T), not hasitem(S,T).
#show full/2. #show item/3. #show fill/2.
"""
empty = ":- full(s(1),0). :- full(s(2),0)."
check("library/main.cp", domain, {
    "0": ("", [0]),
    "1": (empty + ":- not full(s(1),n).", range(1, 4)),
    "2": (empty + ":- not full(s(2),n).", range(1, 3)),
    "3": (":- not fill(s(1),0).", [1]),
})
