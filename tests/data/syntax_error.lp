% A hand-written encoding with a syntax error on line 3 (for compare).
#program base.
h(a,b,0 .
#program step(t).
