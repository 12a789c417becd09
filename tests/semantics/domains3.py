"""Third batch: macros, multi-argument constants, unless in action laws, attributes compared with
fluents, strong_noconcurrency, `*` none actions, rigid heads, negative integers, schematic value
variables in queries, longer horizons."""
from bruteforce import *
from domains import domain, Q_ALL


# g01 macros (plain and with parameters), range bound from a macro
@domain('g01_macros', """
:- macros top -> 2; isOn(#1) -> (on(#1) = true); both -> (isOn(l1) & isOn(l2)).
:- sorts lamp; lvl.
:- objects l1, l2 :: lamp; 0..top :: lvl.
:- variables L :: lamp; N :: lvl.
:- constants on(lamp) :: inertialFluent; sw(lamp) :: exogenousAction; count :: sdFluent(lvl).
sw(L) causes on(L) if -isOn(L).
sw(L) causes -on(L) if isOn(L).
caused count=top if both.
caused count=1 if on(l1) ++ on(l2) & -both.
caused count=0 if -on(l1) & -on(l2).
""", [Q_ALL, ('1', '0: count=0; maxstep: count=top', [(0, A('count', '0')), ('max', A('count', '2'))])])
def _():
    d = Domain('g01')
    d.const('on(l1)', 'inertial').const('on(l2)', 'inertial')
    d.const('sw(l1)', 'exo').const('sw(l2)', 'exo').const('count', 'sd', ['0', '1', '2'])
    for L in ('l1', 'l2'):
        d.causes(A(f'sw({L})'), (f'on({L})', 'true'), Neg(f'on({L})'))
        d.causes(A(f'sw({L})'), (f'on({L})', 'false'), P(f'on({L})'))
    both = And(P('on(l1)'), P('on(l2)'))
    d.caused(('count', '2'), both)
    d.caused(('count', '1'), Or(P('on(l1)'), And(P('on(l2)'), Nt(both))))
    d.caused(('count', '0'), And(Neg('on(l1)'), Neg('on(l2)')))
    return d


# g02 two-argument constants, where with \=, quantifier over a second argument
@domain('g02_binary', """
:- sorts node.
:- objects n1, n2 :: node.
:- variables X, Y :: node.
:- constants link(node,node) :: inertialFluent; cut(node,node) :: exogenousAction;
   isolated(node) :: sdFluent.
cut(X,Y) causes -link(X,Y).
nonexecutable cut(X,Y) if -link(X,Y).
constraint -link(X,X).
caused isolated(X) if [/\\Y | -link(X,Y) & -link(Y,X)].
default -isolated(X).
""", [Q_ALL, ('1', '0: link(n1,n2) & link(n2,n1); maxstep: isolated(n1)',
                [(0, And(P('link(n1,n2)'), P('link(n2,n1)'))), ('max', P('isolated(n1)'))])], ns=(0, 1, 2))
def _():
    d = Domain('g02')
    N = ['n1', 'n2']
    for x in N:
        for y in N:
            d.const(f'link({x},{y})', 'inertial')
    for x in N:
        for y in N:
            d.const(f'cut({x},{y})', 'exo')
    for x in N:
        d.const(f'isolated({x})', 'sd')
    for x in N:
        for y in N:
            d.causes(A(f'cut({x},{y})'), (f'link({x},{y})', 'false'))
            d.nonexecutable(A(f'cut({x},{y})'), Neg(f'link({x},{y})'))
        d.constraint(Neg(f'link({x},{x})'))
        d.caused((f'isolated({x})', 'true'),
                 And(*[And(Neg(f'link({x},{y})'), Neg(f'link({y},{x})')) for y in N]))
        d.default((f'isolated({x})', 'false'))
    return d


# g03 unless in an action static law and in a fluent dynamic law with abAction
@domain('g03_unless_action', """
:- constants p :: inertialFluent; a, c :: exogenousAction; b :: action; ab :: abAction.
caused b if a unless ab.
default -b.
caused ab if c.
b causes p.
c causes -p unless ab.
""", [Q_ALL, ('1', '0: a & c', [(0, And(A('a'), A('c')))], (1, 2))], ns=(0, 1, 2))
def _():
    d = Domain('g03')
    d.const('p', 'inertial').const('a', 'exo').const('c', 'exo').const('b', 'action').const('ab', 'ab')
    d.caused(('b', 'true'), And(A('a'), Neg('ab')))
    d.default(('b', 'false'))
    d.caused(('ab', 'true'), A('c'))
    d.causes(A('b'), ('p', 'true'))
    d.causes(And(A('c'), Neg('ab')), ('p', 'false'))
    return d


# g04 attribute (with arguments) compared with a fluent; attribute in a query
@domain('g04_attr_cmp', """
:- sorts box; place.
:- objects x, y :: box; a, b :: place.
:- variables X :: box; P :: place.
:- constants at(box) :: inertialFluent(place); carry(box) :: exogenousAction;
   dest(box) :: attribute(place) of carry(box).
carry(X) causes at(X)=P if dest(X)=P.
nonexecutable carry(X) if dest(X)=at(X).
nonexecutable carry(x) & carry(y).
""", [Q_ALL, ('1', '0: dest(x)=b', [(0, A('dest(x)', 'b'))], (1, 2)),
      ('2', '0: dest(y)\\=a; maxstep: at(y)=b', [(0, Nt(A('dest(y)', 'a'))), ('max', A('at(y)', 'b'))], (1, 2))],
        ns=(0, 1, 2))
def _():
    d = Domain('g04')
    for X in 'xy':
        d.const(f'at({X})', 'inertial', ['a', 'b'])
    for X in 'xy':
        d.const(f'carry({X})', 'exo')
    for X in 'xy':
        d.const(f'dest({X})', 'attr', ['a', 'b', 'none'], of=f'carry({X})')
    for X in 'xy':
        for P_ in 'ab':
            d.laws.append(('dynamic', (f'at({X})', P_), TRUE, And(A(f'carry({X})'), A(f'dest({X})', P_))))
        d.nonexecutable(A(f'carry({X})'), CEq(f'dest({X})', f'at({X})'))
    d.nonexecutable(And(A('carry(x)'), A('carry(y)')))
    return d


# g05 strong_noconcurrency with a multivalued action with none, plus a Boolean action
@domain('g05_strong_noconc', """
:- sorts color.
:- objects r, g :: color.
:- variables C :: color.
:- constants col :: inertialFluent(color); paint :: exogenousAction(color*); wipe :: exogenousAction;
   clean :: inertialFluent.
paint=C causes col=C.
paint=C causes -clean.
wipe causes clean.
strong_noconcurrency.
""", [Q_ALL, ('1', '0: -clean; maxstep: clean & col=g', [(0, Neg('clean')), ('max', And(P('clean'), A('col', 'g')))])],
        ns=(0, 1, 2, 3))
def _():
    d = Domain('g05')
    d.const('col', 'inertial', ['r', 'g']).const('paint', 'exo', ['r', 'g', 'none']).const('wipe', 'exo')
    d.const('clean', 'inertial')
    for C in 'rg':
        d.causes(A('paint', C), ('col', C))
        d.causes(A('paint', C), ('clean', 'false'))
    d.causes(A('wipe'), ('clean', 'true'))
    for C in 'rg':
        d.laws.append(('static', None, And(A('paint', C), A('wipe'))))
    return d


# g06 noconcurrency with a multivalued action beside Boolean ones (only Boolean ones count)
@domain('g06_noconc_mv', """
:- sorts color.
:- objects r, g :: color.
:- variables C :: color.
:- constants col :: inertialFluent(color); paint :: exogenousAction(color*); wipe, dry :: exogenousAction;
   clean :: inertialFluent.
paint=C causes col=C.
wipe causes clean.
dry causes -clean.
noconcurrency.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('g06')
    d.const('col', 'inertial', ['r', 'g']).const('paint', 'exo', ['r', 'g', 'none'])
    d.const('wipe', 'exo').const('dry', 'exo').const('clean', 'inertial')
    for C in 'rg':
        d.causes(A('paint', C), ('col', C))
    d.causes(A('wipe'), ('clean', 'true'))
    d.causes(A('dry'), ('clean', 'false'))
    d.noconcurrency()
    return d


# g07 static laws with rigid heads depending on rigid constants only
@domain('g07_rigid_heads', """
:- sorts v.
:- objects 0..2 :: v.
:- constants k :: rigid(v); r, u :: rigid; p :: inertialFluent; t :: exogenousAction.
exogenous r.
exogenous u.
caused k=2 if r.
caused k=0 if -r & u.
caused k=1 if -r & -u.
t causes p if -p.
t causes -p if p.
constraint k=0 ->> p.
""", [Q_ALL, ('1', '0: -r', [(0, Neg('r'))]), ('2', 'maxstep: k\\=2 & -p', [('max', And(Nt(A('k', '2')), Neg('p')))])],
        ns=(0, 1, 2, 3))
def _():
    d = Domain('g07')
    d.const('k', 'rigid', ['0', '1', '2']).const('r', 'rigid').const('u', 'rigid')
    d.const('p', 'inertial').const('t', 'exo')
    d.exogenous('r')
    d.exogenous('u')
    d.caused(('k', '2'), P('r'))
    d.caused(('k', '0'), And(Neg('r'), P('u')))
    d.caused(('k', '1'), And(Neg('r'), Neg('u')))
    d.causes(A('t'), ('p', 'true'), Neg('p'))
    d.causes(A('t'), ('p', 'false'), P('p'))
    d.constraint(Imp(A('k', '0'), P('p')))
    return d


# g08 negative integers, schematic value variables in queries
@domain('g08_negint_schematic', """
:- sorts z.
:- objects -2..2 :: z.
:- variables N :: z.
:- constants c :: inertialFluent(z); inc, dec :: exogenousAction.
inc causes c=N+1 if c=N where N < 2.
dec causes c=N-1 if c=N where N > -2.
nonexecutable inc & dec.
""", [Q_ALL,
      ('1', '0: c=N ->> N > 0; maxstep: c=-2', [(0, Or(A('c', '1'), A('c', '2'))), ('max', A('c', '-2'))]),
      ('2', 'maxstep: [\\/N | c=N & N < 0]', [('max', Or(A('c', '-1'), A('c', '-2')))]),
      ('3', '0: c\\=N ++ N = 0', [(0, A('c', '0'))])],
        ns=(0, 1, 2, 3, 4))
def _():
    d = Domain('g08')
    vs = ['-2', '-1', '0', '1', '2']
    d.const('c', 'inertial', vs).const('inc', 'exo').const('dec', 'exo')
    for N in range(-2, 2):
        d.causes(A('inc'), ('c', str(N + 1)), A('c', str(N)))
    for N in range(-1, 3):
        d.causes(A('dec'), ('c', str(N - 1)), A('c', str(N)))
    d.nonexecutable(And(A('inc'), A('dec')))
    return d


# g09 longer horizons: a counter that must climb (ranged queries find the first length)
@domain('g09_long', """
:- sorts v.
:- objects 0..4 :: v.
:- variables N :: v.
:- constants c :: inertialFluent(v); up :: exogenousAction; mark :: simpleFluent.
up causes c=N+1 if c=N where N < 4.
caused mark after up.
caused -mark after -up.
""", [Q_ALL, ('1', '0: c=0; maxstep: c=4', [(0, A('c', '0')), ('max', A('c', '4'))]),
      ('2', '0: c=1 & -mark; maxstep: c=3 & -mark', [(0, And(A('c', '1'), Neg('mark'))), ('max', And(A('c', '3'), Neg('mark')))])],
        ns=(0, 1, 2, 3, 4, 5, 6))
def _():
    d = Domain('g09')
    d.const('c', 'inertial', [str(i) for i in range(5)]).const('up', 'exo').const('mark', 'simple')
    for N in range(4):
        d.causes(A('up'), ('c', str(N + 1)), A('c', str(N)))
    d.caused(('mark', 'true'), TRUE, after=A('up'))
    d.caused(('mark', 'false'), TRUE, after=Neg('up'))
    return d


# g10 default on a simple fluent (free at 0, default later), default multivalued with if
@domain('g10_default_simple', """
:- sorts v.
:- objects 0..2 :: v.
:- constants q :: simpleFluent; m :: simpleFluent(v); a :: exogenousAction.
default q.
a causes -q.
default m=0.
default m=1 if q.
a causes m=2.
""", [Q_ALL, ('1', '0: m=2 & -q; maxstep: m=1', [(0, And(A('m', '2'), Neg('q'))), ('max', A('m', '1'))])],
        ns=(0, 1, 2, 3))
def _():
    d = Domain('g10')
    d.const('q', 'simple').const('m', 'simple', ['0', '1', '2']).const('a', 'exo')
    d.default(('q', 'true'))
    d.causes(A('a'), ('q', 'false'))
    d.default(('m', '0'))
    d.default(('m', '1'), P('q'))
    d.causes(A('a'), ('m', '2'))
    return d


# g11 nonexecutable non-exogenous action; action caused by a fluent condition
@domain('g11_nonexec_action', """
:- constants p, q :: inertialFluent; fire :: action; t :: exogenousAction.
caused fire if p & q.
default -fire.
fire causes -p.
t causes q.
nonexecutable t if q.
nonexecutable fire if -q.
""", [Q_ALL, ('1', '0: p & -q; maxstep: -p', [(0, And(P('p'), Neg('q'))), ('max', Neg('p'))])], ns=(0, 1, 2, 3))
def _():
    d = Domain('g11')
    d.const('p', 'inertial').const('q', 'inertial').const('fire', 'action').const('t', 'exo')
    d.caused(('fire', 'true'), And(P('p'), P('q')))
    d.default(('fire', 'false'))
    d.causes(A('fire'), ('p', 'false'))
    d.causes(A('t'), ('q', 'true'))
    d.nonexecutable(A('t'), P('q'))
    d.nonexecutable(A('fire'), Neg('q'))
    return d
