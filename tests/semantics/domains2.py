"""Second batch: variables, where, schematic query variables, arithmetic, Boolean equalities,
rigid laws, quantifiers in after-parts and queries, step variables in queries."""
from bruteforce import *
from domains import domain, Q_ALL

ITEMS = ['i1', 'i2', 'i3']


# e01 variables, where with term order, quantifier with object equality inside
@domain('e01_vars_where', """
:- sorts item.
:- objects i1, i2, i3 :: item.
:- variables X, Y :: item.
:- constants on(item) :: inertialFluent; flip(item) :: exogenousAction;
   lonely(item) :: sdFluent; crowd :: sdFluent.
flip(X) causes on(X) if -on(X).
flip(X) causes -on(X) if on(X).
caused lonely(X) if on(X) & [/\\Y | Y=X ++ -on(Y)].
default -lonely(X).
caused crowd if on(X) & on(Y) where X @< Y.
default -crowd.
nonexecutable flip(X) & flip(Y) where X @< Y.
""", [Q_ALL,
      ('1', '0: on(X)', [(0, And(*[P(f'on({x})') for x in ITEMS]))]),
      ('2', '0: -on(X) ++ lonely(X)', [(0, And(*[Or(Neg(f'on({x})'), P(f'lonely({x})')) for x in ITEMS]))]),
      ('3', 'maxstep: [\\/X | lonely(X)]; 0: -crowd & on(i1)', [('max', Or(*[P(f'lonely({x})') for x in ITEMS])), (0, And(Neg('crowd'), P('on(i1)')))]),
      ('4', '0: -on(X); maxstep: crowd', [(0, And(*[Neg(f'on({x})') for x in ITEMS])), ('max', P('crowd'))])],
        ns=(0, 1, 2))
def _():
    d = Domain('e01')
    for x in ITEMS:
        d.const(f'on({x})', 'inertial')
    for x in ITEMS:
        d.const(f'flip({x})', 'exo')
    for x in ITEMS:
        d.const(f'lonely({x})', 'sd')
    d.const('crowd', 'sd')
    for x in ITEMS:
        d.causes(A(f'flip({x})'), (f'on({x})', 'true'), Neg(f'on({x})'))
        d.causes(A(f'flip({x})'), (f'on({x})', 'false'), P(f'on({x})'))
        d.caused((f'lonely({x})', 'true'),
                 And(P(f'on({x})'), And(*[TRUE if y == x else Neg(f'on({y})') for y in ITEMS])))
        d.default((f'lonely({x})', 'false'))
    for i, x in enumerate(ITEMS):
        for y in ITEMS[i + 1:]:
            d.caused(('crowd', 'true'), And(P(f'on({x})'), P(f'on({y})')))
            d.nonexecutable(And(A(f'flip({x})'), A(f'flip({y})')))
    d.default(('crowd', 'false'))
    return d


# e02 Boolean constants compared with = and \=, explicit =true / =false
@domain('e02_bool_eq', """
:- constants p, q :: inertialFluent; e, ne :: sdFluent; a :: exogenousAction.
caused e if p=q.
default -e.
caused ne if p\\=q.
default -ne.
a causes p=true if q=false.
a causes q=false if p=true.
""", [Q_ALL, ('1', '0: e; maxstep: p=false', [(0, P('e')), ('max', Neg('p'))]),
      ('2', 'maxstep: ne=true', [('max', P('ne'))])])
def _():
    d = Domain('e02')
    d.const('p', 'inertial').const('q', 'inertial').const('e', 'sd').const('ne', 'sd').const('a', 'exo')
    d.caused(('e', 'true'), CEq('p', 'q'))
    d.default(('e', 'false'))
    d.caused(('ne', 'true'), CEq('p', 'q', '!='))
    d.default(('ne', 'false'))
    d.causes(A('a'), ('p', 'true'), Neg('q'))
    d.causes(A('a'), ('q', 'false'), P('p'))
    return d


# e03 rigid constant in dynamic laws, arithmetic heads, `rigid` law on an exogenous simple fluent
@domain('e03_rigid_arith', """
:- sorts v.
:- objects 0..2 :: v.
:- variables V :: v.
:- constants goal :: rigid(v); c :: inertialFluent(v); inc :: exogenousAction; m :: simpleFluent(v).
exogenous goal.
inc causes c=V+1 if c=V where V < 2.
nonexecutable inc if c=goal.
exogenous m.
rigid m.
""", [Q_ALL, ('1', '0: c=0; maxstep: c=goal', [(0, A('c', '0')), ('max', CEq('c', 'goal'))]),
      ('2', '(0: m) \\= (maxstep: m)', [(0, ('cmp', '!=', ('c@', 'm', 0), ('c@', 'm', 'max')))], (1, 2))],
        ns=(0, 1, 2))
def _():
    d = Domain('e03')
    vs = ['0', '1', '2']
    d.const('goal', 'rigid', vs).const('c', 'inertial', vs).const('inc', 'exo').const('m', 'simple', vs)
    d.exogenous('goal')
    for V in (0, 1):
        d.causes(A('inc'), ('c', str(V + 1)), A('c', str(V)))
    d.nonexecutable(A('inc'), CEq('c', 'goal'))
    d.exogenous('m')
    for V in vs:
        d.caused(None, Nt(A('m', V)), after=A('m', V))
    return d


# e04 exogenous multivalued sdFluent, inertial law on a multivalued simple fluent,
#     static law on a simple fluent
@domain('e04_exo_sd_mv', """
:- sorts v.
:- objects 0..2 :: v.
:- constants d :: sdFluent(v); e :: simpleFluent(v); t :: exogenousAction.
exogenous d.
inertial e.
t causes e=0.
caused e=2 if d=2.
""", [Q_ALL, ('1', '0: e=1; maxstep: e=1', [(0, A('e', '1')), ('max', A('e', '1'))])], ns=(0, 1, 2))
def _():
    d = Domain('e04')
    vs = ['0', '1', '2']
    d.const('d', 'sd', vs).const('e', 'simple', vs).const('t', 'exo')
    d.exogenous('d')
    d.inertial('e')
    d.causes(A('t'), ('e', '0'))
    d.caused(('e', '2'), A('d', '2'))
    return d


# e05 arithmetic with where, comparison between two constants
@domain('e05_arith_cmp', """
:- sorts n.
:- objects 0..3 :: n.
:- variables N, M :: n.
:- constants x, y :: inertialFluent(n); up, dn :: exogenousAction; big :: sdFluent.
up causes x=N+1 if x=N where N < 3.
dn causes y=N-1 if y=N where N > 0.
caused big if x > y.
default -big.
impossible x=N & y=M where N + M > 4.
""", [Q_ALL, ('1', '0: x=0 & y=3; maxstep: big', [(0, And(A('x', '0'), A('y', '3'))), ('max', P('big'))]),
      ('2', '0: x >= y; maxstep: x < y', [(0, ('cmp', '>=', ('c', 'x', 0), ('c', 'y', 0))), ('max', ('cmp', '<', ('c', 'x', 0), ('c', 'y', 0)))])],
        ns=(0, 1, 2))
def _():
    d = Domain('e05')
    vs = ['0', '1', '2', '3']
    d.const('x', 'inertial', vs).const('y', 'inertial', vs).const('up', 'exo').const('dn', 'exo')
    d.const('big', 'sd')
    for N in range(3):
        d.causes(A('up'), ('x', str(N + 1)), A('x', str(N)))
    for N in range(1, 4):
        d.causes(A('dn'), ('y', str(N - 1)), A('y', str(N)))
    d.caused(('big', 'true'), ('cmp', '>', ('c', 'x', 0), ('c', 'y', 0)))
    d.default(('big', 'false'))
    for N in range(4):
        for M in range(4):
            if N + M > 4:
                d.impossible(And(A('x', str(N)), A('y', str(M))))
    return d


# e06 quantifiers in after-parts; supersort variables; step variables in queries
@domain('e06_quant_after', """
:- sorts thing >> lamp.
:- objects l1, l2 :: lamp; p1 :: thing.
:- sorts stepnum.
:- objects 0..3 :: stepnum.
:- variables T :: thing; L :: lamp; S :: step; K :: stepnum.
:- constants on(thing) :: inertialFluent; sw(lamp) :: exogenousAction; alarm :: simpleFluent.
sw(L) causes on(L).
caused on(p1) after [\\/L | sw(L)].
caused alarm after [\\/L | sw(L)].
caused -alarm after [/\\L | -sw(L)].
""", [Q_ALL,
      ('1', '0: [/\\T | -on(T)]; maxstep: alarm', [(0, And(*[Neg(f'on({t})') for t in ('l1', 'l2', 'p1')])), ('max', P('alarm'))]),
      ('2', '[/\\S | (S: -alarm)]', lambda n: [(0, And(*[At(t, Neg('alarm')) for t in range(n + 1)]))]),
      ('3', '[\\/S | (S: on(p1))]', lambda n: [(0, Or(*[At(t, P('on(p1)')) for t in range(n + 1)]))]),
      ('4', '0: -on(l1); [/\\S | (S: -on(l2))]', lambda n: [(0, Neg('on(l1)')), (0, And(*[At(t, Neg('on(l2)')) for t in range(n + 1)]))]),
      ('5', '[/\\K | K =< maxstep ->> (K: -on(l2))]', lambda n: [(0, And(*[At(t, Neg('on(l2)')) for t in range(n + 1)]))]),
      ('6', '[\\/K | K =< maxstep & (K: on(p1))]', lambda n: [(0, Or(*[At(t, P('on(p1)')) for t in range(n + 1)]))])],
        ns=(0, 1, 2))
def _():
    d = Domain('e06')
    for t in ('l1', 'l2', 'p1'):
        d.const(f'on({t})', 'inertial')
    d.const('sw(l1)', 'exo').const('sw(l2)', 'exo').const('alarm', 'simple')
    for L in ('l1', 'l2'):
        d.causes(A(f'sw({L})'), (f'on({L})', 'true'))
    d.caused(('on(p1)', 'true'), TRUE, after=Or(A('sw(l1)'), A('sw(l2)')))
    d.caused(('alarm', 'true'), TRUE, after=Or(A('sw(l1)'), A('sw(l2)')))
    d.caused(('alarm', 'false'), TRUE, after=And(Neg('sw(l1)'), Neg('sw(l2)')))
    return d
