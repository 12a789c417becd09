"""Eighth batch: laws whose value is a sum over several constants' values, which the standard
translation factors into an auxiliary atom (src/cplus/factor.rs), with odd negative sums where
C+'s `//` truncates toward zero."""
from bruteforce import *
from domains import domain, Q_ALL


# m01 a cart moved by the average of its old and new velocity (spacecraft's law)
@domain('m01_factored_average', """
:- sorts place; speed.
:- objects 0..3 :: place; -2..2 :: speed.
:- variables P :: place; V, V1 :: speed.
:- constants pos :: simpleFluent(place); vel :: inertialFluent(speed); push, brake :: exogenousAction.
push causes vel = V+1 if vel = V where V < 2.
brake causes vel = V-2 if vel = V where V > -1.
caused pos = P+((V+V1)//2) if vel = V1 after vel = V & pos = P where P+((V+V1)//2) >= 0 & P+((V+V1)//2) =< 3.
""", [Q_ALL, ('1', '0: pos=0 & vel=0; maxstep: pos=2', [(0, And(A('pos', '0'), A('vel', '0'))), ('max', A('pos', '2'))])],
        ns=(0, 1, 2))
def _():
    d = Domain('m01')
    speeds = [str(v) for v in range(-2, 3)]
    d.const('pos', 'simple', [str(p) for p in range(4)]).const('vel', 'inertial', speeds)
    d.const('push', 'exo').const('brake', 'exo')
    for v in range(-2, 3):
        if v < 2:
            d.causes(A('push'), ('vel', str(v + 1)), A('vel', str(v)))
        if v > -1:
            d.causes(A('brake'), ('vel', str(v - 2)), A('vel', str(v)))
    for p in range(4):
        for v in range(-2, 3):
            for v1 in range(-2, 3):
                s = p + int((v + v1) / 2)  # Prolog's // truncates toward zero
                if 0 <= s <= 3:
                    d.caused(('pos', str(s)), A('vel', str(v1)), after=And(A('vel', str(v)), A('pos', str(p))))
    return d
