"""Sixth batch: bodies with a comparison between two constants among three or more atoms (the shape
project.rs splits), inside loops, under negation, in action laws and in after-parts; with
schematic variables."""
from bruteforce import *
from domains import domain, Q_ALL

V3 = ['0', '1', '2']


def cmp(op, c1, c2, dt1=0, dt2=0):
    return ('cmp', op, ('c', c1, dt1), ('c', c2, dt2))


@domain('p01_proj_loop', """
:- sorts v.
:- objects 0..2 :: v.
:- constants c, d :: sdFluent(v); s :: sdFluent; p, q :: inertialFluent.
caused s if c < d & p & q.
default -s.
caused d=2 if s.
default d=0.
exogenous c.
""", [Q_ALL, ('1', '0: s', [(0, P('s'))])], ns=(0, 1))
def _():
    d = Domain('p01')
    d.const('c', 'sd', V3).const('d', 'sd', V3).const('s', 'sd').const('p', 'inertial').const('q', 'inertial')
    d.caused(('s', 'true'), And(cmp('<', 'c', 'd'), P('p'), P('q')))
    d.default(('s', 'false'))
    d.caused(('d', '2'), P('s'))
    d.default(('d', '0'))
    d.exogenous('c')
    return d


@domain('p02_proj_vars', """
:- sorts car; place.
:- objects a, b :: car; 0..2 :: place.
:- variables C, C1 :: car; P :: place.
:- constants pos(car) :: inertialFluent(place); mark(car) :: inertialFluent; ahead(car,car) :: sdFluent;
   adv(car) :: exogenousAction.
adv(C) causes pos(C)=P+1 if pos(C)=P where P < 2.
caused ahead(C1,C) if mark(C1) & pos(C1) > pos(C) & -mark(C) where C\\=C1.
default -ahead(C1,C).
caused mark(C) if ahead(C,C1).
nonexecutable adv(C) if pos(C1) >= pos(C) & mark(C1) & adv(C1) where C\\=C1.
""", [Q_ALL, ('1', '0: ahead(a,b)', [(0, P('ahead(a,b)'))]),
      ('2', '0: -mark(a) & -mark(b); maxstep: ahead(b,a)', [(0, And(Neg('mark(a)'), Neg('mark(b)'))), ('max', P('ahead(b,a)'))])],
        ns=(0, 1, 2))
def _():
    d = Domain('p02')
    cars = ['a', 'b']
    for C in cars:
        d.const(f'pos({C})', 'inertial', V3)
    for C in cars:
        d.const(f'mark({C})', 'inertial')
    for C in cars:
        for C1 in cars:
            d.const(f'ahead({C1},{C})', 'sd')
    for C in cars:
        d.const(f'adv({C})', 'exo')
    for C in cars:
        for P_ in range(2):
            d.causes(A(f'adv({C})'), (f'pos({C})', str(P_ + 1)), A(f'pos({C})', str(P_)))
    for C in cars:
        for C1 in cars:
            if C != C1:
                d.caused((f'ahead({C1},{C})', 'true'),
                         And(P(f'mark({C1})'), cmp('>', f'pos({C1})', f'pos({C})'), Neg(f'mark({C})')))
                d.nonexecutable(A(f'adv({C})'), And(cmp('>=', f'pos({C1})', f'pos({C})'), P(f'mark({C1})'), A(f'adv({C1})')))
            d.default((f'ahead({C1},{C})', 'false'))
    for C in cars:
        for C1 in cars:
            d.caused((f'mark({C})', 'true'), P(f'ahead({C},{C1})'))
    return d


@domain('p03_proj_neg', """
:- sorts v.
:- objects 0..2 :: v.
:- variables V :: v.
:- constants c, d :: inertialFluent(v); p :: inertialFluent; r :: sdFluent; t :: exogenousAction(v).
caused r if -(c > d & p & c\\=1).
default -r.
t=V causes c=V if -(d < c & p & r) where V \\= 0.
""", [Q_ALL, ('1', '0: r; maxstep: -r', [(0, P('r')), ('max', Neg('r'))])], ns=(0, 1, 2))
def _():
    d = Domain('p03')
    d.const('c', 'inertial', V3).const('d', 'inertial', V3).const('p', 'inertial').const('r', 'sd')
    d.const('t', 'exo', V3)
    d.caused(('r', 'true'), Nt(And(cmp('>', 'c', 'd'), P('p'), Nt(A('c', '1')))))
    d.default(('r', 'false'))
    for V in ('1', '2'):
        d.causes(A('t', V), ('c', V), Nt(And(cmp('<', 'd', 'c'), P('p'), P('r'))))
    return d


@domain('p04_proj_after', """
:- sorts v.
:- objects 0..2 :: v.
:- variables V :: v.
:- constants c, d :: inertialFluent(v); p :: simpleFluent; a, b :: exogenousAction.
caused p after c = d & a & -b.
caused -p after -(c = d & a & -b).
a causes d=V if c=V & b.
b causes c=0.
constraint c=2 ->> d \\= 2.
""", [Q_ALL, ('1', '0: c\\=d; maxstep: p', [(0, CEq('c', 'd', '!=')), ('max', P('p'))])], ns=(0, 1, 2))
def _():
    d = Domain('p04')
    d.const('c', 'inertial', V3).const('d', 'inertial', V3).const('p', 'simple').const('a', 'exo').const('b', 'exo')
    cond = And(CEq('c', 'd'), A('a'), Neg('b'))
    d.caused(('p', 'true'), TRUE, after=cond)
    d.caused(('p', 'false'), TRUE, after=Nt(cond))
    for V in V3:
        d.causes(A('a'), ('d', V), And(A('c', V), A('b')))
    d.causes(A('b'), ('c', '0'))
    d.constraint(Imp(A('c', '2'), Nt(A('d', '2'))))
    return d


@domain('p05_proj_action_cmp', """
:- sorts v.
:- objects 0..2 :: v.
:- variables V :: v.
:- constants c, e :: inertialFluent(v); m :: exogenousAction(v); x :: action; p :: inertialFluent.
caused x if m = c & p & m \\= e.
default -x.
x causes p=false.
m=V causes e=V.
nonexecutable m=V if V > c & e > c & p.
""", [Q_ALL, ('1', '0: x', [(0, A('x'))], (1, 2))], ns=(0, 1, 2))
def _():
    d = Domain('p05')
    d.const('c', 'inertial', V3).const('e', 'inertial', V3).const('m', 'exo', V3).const('x', 'action')
    d.const('p', 'inertial')
    d.caused(('x', 'true'), And(CEq('m', 'c'), P('p'), CEq('m', 'e', '!=')))
    d.default(('x', 'false'))
    d.causes(A('x'), ('p', 'false'))
    for V in V3:
        d.causes(A('m', V), ('e', V))
        d.nonexecutable(A('m', V), And(('cmp', '>', ('v', V), ('c', 'c', 0)), cmp('>', 'e', 'c'), P('p')))
    return d
