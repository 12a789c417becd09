"""Tiny C+ domains, each written twice: as CCalc-syntax text and as bruteforce.Domain data.
Each entry: (name, cp_text, build(), queries) with queries = [(label, cp_items, py_items, ns)].
The .cp query is emitted as `:- query label :: L; maxstep :: 0; cp_items.`; maxstep is then
overridden with --maxstep n for each n in ns."""
from bruteforce import *

DOMAINS = []


def domain(name, cp, queries, ns=(0, 1, 2, 3)):
    def deco(build):
        qs = [(q[0], q[1], q[2], tuple(q[3]) if len(q) > 3 else ns) for q in queries]
        DOMAINS.append((name, cp, build, qs))
        return build
    return deco

Q_ALL = ('0', '', [])

# 01 inertial fluent + exogenous action + causes
@domain('d01_inertial_exo', """
:- constants p :: inertialFluent; a :: exogenousAction.
a causes p.
""", [Q_ALL,
      ('1', '0: -p; maxstep: p', [(0, Neg('p')), ('max', P('p'))]),
      ('2', '1: -p', [(1, Neg('p'))], (1, 2, 3))])
def _():
    d = Domain('d01')
    d.const('p', 'inertial').const('a', 'exo')
    d.causes(A('a'), ('p', 'true'))
    return d

# 02 simple fluent, caused at every later step
@domain('d02_simple', """
:- constants q :: simpleFluent; a :: exogenousAction.
a causes q.
caused -q after -a.
""", [Q_ALL, ('1', 'maxstep: q', [('max', P('q'))]),
      ('2', '0: q; maxstep-1: -a', [(0, P('q')), (('max', -1), Neg('a'))], (1, 2, 3))])
def _():
    d = Domain('d02')
    d.const('q', 'simple').const('a', 'exo')
    d.causes(A('a'), ('q', 'true'))
    d.caused(('q', 'false'), TRUE, after=Neg('a'))
    return d

# 03 simple fluent without laws: free at 0 only
@domain('d03_simple_nolaw', """
:- constants q :: simpleFluent; p :: inertialFluent.
""", [Q_ALL])
def _():
    d = Domain('d03')
    d.const('q', 'simple').const('p', 'inertial')
    return d

# 04 sdFluent with a default, determined by an inertial fluent
@domain('d04_sd_default', """
:- constants p :: inertialFluent; r :: sdFluent; a :: exogenousAction.
a causes p if -p.
a causes -p if p.
caused r if p.
default -r.
""", [Q_ALL, ('1', '0: r; maxstep: -r', [(0, P('r')), ('max', Neg('r'))])])
def _():
    d = Domain('d04')
    d.const('p', 'inertial').const('r', 'sd').const('a', 'exo')
    d.causes(A('a'), ('p', 'true'), Neg('p'))
    d.causes(A('a'), ('p', 'false'), P('p'))
    d.caused(('r', 'true'), P('p'))
    d.default(('r', 'false'))
    return d

# 05 static loop among sdFluents with defaults: the loop may hold (causal `if` is a condition)
@domain('d05_loop_default', """
:- constants p, q :: sdFluent; s :: inertialFluent; t :: exogenousAction.
caused p if q.
caused q if p.
default -p.
default -q.
caused p if s.
t causes s if -s.
""", [Q_ALL, ('1', '0: -s & p', [(0, And(Neg('s'), P('p')))]),
      ('2', 'maxstep: -p ++ -q', [('max', Or(Neg('p'), Neg('q')))])])
def _():
    d = Domain('d05')
    d.const('p', 'sd').const('q', 'sd').const('s', 'inertial').const('t', 'exo')
    d.caused(('p', 'true'), P('q'))
    d.caused(('q', 'true'), P('p'))
    d.default(('p', 'false'))
    d.default(('q', 'false'))
    d.caused(('p', 'true'), P('s'))
    d.causes(A('t'), ('s', 'true'), Neg('s'))
    return d

# 06 static loop without defaults: only the loop state
@domain('d06_loop_nodefault', """
:- constants p, q :: sdFluent; a :: exogenousAction.
caused p if q.
caused q if p.
""", [Q_ALL])
def _():
    d = Domain('d06')
    d.const('p', 'sd').const('q', 'sd').const('a', 'exo')
    d.caused(('p', 'true'), P('q'))
    d.caused(('q', 'true'), P('p'))
    return d

# 07 negative loop with defaults: exactly one of p, q
@domain('d07_negloop', """
:- constants p, q :: sdFluent.
caused p if -q.
caused q if -p.
default -p.
default -q.
""", [Q_ALL, ('1', '0: p', [(0, P('p'))])], ns=(0, 1, 2))
def _():
    d = Domain('d07')
    d.const('p', 'sd').const('q', 'sd')
    d.caused(('p', 'true'), Neg('q'))
    d.caused(('q', 'true'), Neg('p'))
    d.default(('p', 'false'))
    d.default(('q', 'false'))
    return d

# 08 multivalued fluents, c1=c2 and c1\=c2 in bodies and queries
@domain('d08_multivalued_cmp', """
:- sorts obj; place.
:- objects x, y :: obj; a, b :: place.
:- variables P :: place.
:- constants loc(obj) :: inertialFluent(place); together :: sdFluent; apart :: sdFluent;
   go(place) :: exogenousAction.
go(P) causes loc(x)=P.
nonexecutable go(a) & go(b).
caused together if loc(x)=loc(y).
default -together.
caused apart if loc(x)\\=loc(y).
default -apart.
""", [Q_ALL,
      ('1', 'maxstep: loc(x)=loc(y)', [('max', CEq('loc(x)', 'loc(y)'))]),
      ('2', '0: loc(x)\\=loc(y); maxstep: together', [(0, CEq('loc(x)', 'loc(y)', '!=')), ('max', P('together'))]),
      ('3', '0: apart & loc(y)=a; 1: loc(x)=loc(y); maxstep: apart', [(0, And(P('apart'), A('loc(y)', 'a'))), (1, CEq('loc(x)', 'loc(y)')), ('max', P('apart'))], (1, 2, 3))])
def _():
    d = Domain('d08')
    d.const('loc(x)', 'inertial', ['a', 'b']).const('loc(y)', 'inertial', ['a', 'b'])
    d.const('together', 'sd').const('apart', 'sd')
    d.const('go(a)', 'exo').const('go(b)', 'exo')
    for P_ in 'ab':
        d.causes(A(f'go({P_})'), ('loc(x)', P_))
    d.nonexecutable(And(A('go(a)'), A('go(b)')))
    d.caused(('together', 'true'), CEq('loc(x)', 'loc(y)'))
    d.default(('together', 'false'))
    d.caused(('apart', 'true'), CEq('loc(x)', 'loc(y)', '!='))
    d.default(('apart', 'false'))
    return d

# 09 nonexecutable with fluent condition and with a conjunction of actions
@domain('d09_nonexec', """
:- constants p, q :: inertialFluent; a, b, c :: exogenousAction.
a causes p.
b causes q.
c causes -p.
nonexecutable a if p.
nonexecutable a & c.
nonexecutable b if -p & q.
""", [Q_ALL, ('1', '0: -p & -q; maxstep: p & q', [(0, And(Neg('p'), Neg('q'))), ('max', And(P('p'), P('q')))])])
def _():
    d = Domain('d09')
    d.const('p', 'inertial').const('q', 'inertial')
    for x in 'abc':
        d.const(x, 'exo')
    d.causes(A('a'), ('p', 'true'))
    d.causes(A('b'), ('q', 'true'))
    d.causes(A('c'), ('p', 'false'))
    d.nonexecutable(A('a'), P('p'))
    d.nonexecutable(And(A('a'), A('c')))
    d.nonexecutable(A('b'), And(Neg('p'), P('q')))
    return d

# 10 static and dynamic constraints, implication and negated conjunction
@domain('d10_constraints', """
:- constants p, q, r :: inertialFluent; tp, tq :: exogenousAction.
tp causes p if -p.
tp causes -p if p.
tq causes q if -q.
tq causes -q if q.
constraint p ->> q.
constraint -(q & r).
constraint r after tp.
""", [Q_ALL, ('1', 'maxstep: p', [('max', P('p'))])])
def _():
    d = Domain('d10')
    d.const('p', 'inertial').const('q', 'inertial').const('r', 'inertial')
    d.const('tp', 'exo').const('tq', 'exo')
    for x, a in (('p', 'tp'), ('q', 'tq')):
        d.causes(A(a), (x, 'true'), Neg(x))
        d.causes(A(a), (x, 'false'), P(x))
    d.constraint(Imp(P('p'), P('q')))
    d.constraint(Nt(And(P('q'), P('r'))))
    d.constraint(P('r'), after=A('tp'))
    return d

# 11 unless with an abAction (dynamic laws)
@domain('d11_unless', """
:- constants fed :: inertialFluent; feed1, feed2 :: exogenousAction; broken :: abAction.
feed1 causes fed unless broken.
feed2 causes fed unless broken.
caused broken if feed1 & feed2.
""", [Q_ALL, ('1', '0: -fed; maxstep: fed', [(0, Neg('fed')), ('max', P('fed'))]),
      ('2', '0: broken', [(0, P('broken'))], (1, 2))])
def _():
    d = Domain('d11')
    d.const('fed', 'inertial').const('feed1', 'exo').const('feed2', 'exo').const('broken', 'ab')
    d.causes(And(A('feed1'), Neg('broken')), ('fed', 'true'))
    d.causes(And(A('feed2'), Neg('broken')), ('fed', 'true'))
    d.caused(('broken', 'true'), And(A('feed1'), A('feed2')))
    return d

# 12 rigid constants made free by exogenous, comparisons between constants
@domain('d12_rigid', """
:- sorts num.
:- objects 1..3 :: num.
:- variables N :: num.
:- constants k :: rigid(num); r :: 0..1; lvl :: inertialFluent(num); inc :: exogenousAction.
exogenous k.
exogenous r.
inc causes lvl=N if lvl=N-1.
impossible lvl > k.
""", [Q_ALL, ('1', '0: lvl=1; maxstep: lvl=k', [(0, A('lvl', '1')), ('max', CEq('lvl', 'k'))]),
      ('2', '(0: lvl) \\= (1: lvl)', [(0, ('cmp', '!=', ('c@', 'lvl', 0), ('c@', 'lvl', 1)))], (1, 2))])
def _():
    d = Domain('d12')
    d.const('k', 'rigid', ['1', '2', '3']).const('r', 'rigid', ['0', '1'])
    d.const('lvl', 'inertial', ['1', '2', '3']).const('inc', 'exo')
    d.exogenous('k')
    d.exogenous('r')
    for N in (2, 3):
        d.causes(A('inc'), ('lvl', str(N)), A('lvl', str(N - 1)))
    d.impossible(('cmp', '>', ('c', 'lvl', 0), ('c', 'k', 0)))
    return d

# 13 may cause
@domain('d13_maycause', """
:- constants wet :: inertialFluent; rain :: exogenousAction.
rain may cause wet.
""", [Q_ALL, ('1', '0: -wet; maxstep: wet', [(0, Neg('wet')), ('max', P('wet'))])])
def _():
    d = Domain('d13')
    d.const('wet', 'inertial').const('rain', 'exo')
    d.may_cause(A('rain'), ('wet', 'true'))
    return d

# 14 possibly caused / default for a non-exogenous action
@domain('d14_possibly_action', """
:- constants p :: inertialFluent; b :: action; a :: exogenousAction.
default -b.
possibly caused b if -p.
b causes p.
a causes -p.
""", [Q_ALL, ('1', '0: -p; maxstep: -p', [(0, Neg('p')), ('max', Neg('p'))]),
      ('2', '0: b & a', [(0, And(A('b'), A('a')))], (1, 2))])
def _():
    d = Domain('d14')
    d.const('p', 'inertial').const('b', 'action').const('a', 'exo')
    d.default(('b', 'false'))
    d.default(('b', 'true'), Neg('p'))
    d.causes(A('b'), ('p', 'true'))
    d.causes(A('a'), ('p', 'false'))
    return d

# 15 action caused by a static law on actions and by `A causes B if G` (action head)
@domain('d15_action_static', """
:- constants p, q :: inertialFluent; a :: exogenousAction; b, c :: action.
caused b if a.
a causes c if p.
default -b.
default -c.
b causes q.
c causes -p.
a causes p.
""", [Q_ALL, ('1', '0: p & -q; 1: -p & q', [(0, And(P('p'), Neg('q'))), (1, And(Neg('p'), P('q')))], (1, 2))])
def _():
    d = Domain('d15')
    d.const('p', 'inertial').const('q', 'inertial').const('a', 'exo')
    d.const('b', 'action').const('c', 'action')
    d.caused(('b', 'true'), A('a'))
    d.causes(A('a'), ('c', 'true'), P('p'))
    d.default(('b', 'false'))
    d.default(('c', 'false'))
    d.causes(A('b'), ('q', 'true'))
    d.causes(A('c'), ('p', 'false'))
    d.causes(A('a'), ('p', 'true'))
    return d

# 16 disjunction in a body; implication and negation in queries
@domain('d16_disj', """
:- constants p, q :: inertialFluent; r :: sdFluent; tp, tq :: exogenousAction.
caused r if p ++ q.
default -r.
tp causes p if -p.
tp causes -p if p.
tq causes q.
""", [Q_ALL, ('1', 'maxstep: r ->> p', [('max', Imp(P('r'), P('p')))]),
      ('2', '1: -(p ++ q) & r', [(1, And(Nt(Or(P('p'), P('q'))), P('r')))], (1, 2))])
def _():
    d = Domain('d16')
    d.const('p', 'inertial').const('q', 'inertial').const('r', 'sd')
    d.const('tp', 'exo').const('tq', 'exo')
    d.caused(('r', 'true'), Or(P('p'), P('q')))
    d.default(('r', 'false'))
    d.causes(A('tp'), ('p', 'true'), Neg('p'))
    d.causes(A('tp'), ('p', 'false'), P('p'))
    d.causes(A('tq'), ('q', 'true'))
    return d

# 17 implication, negated conjunction and equivalence in bodies
@domain('d17_imp_body', """
:- constants p, q :: inertialFluent; r, s, e :: sdFluent; a :: exogenousAction.
caused r if p ->> q.
default -r.
caused s if -(p & q).
default -s.
caused e if p <-> q.
default -e.
a causes q if p.
""", [Q_ALL, ('1', '0: r & s & -e', [(0, And(P('r'), P('s'), Neg('e')))]),
      ('2', 'maxstep: -r', [('max', Neg('r'))])])
def _():
    d = Domain('d17')
    d.const('p', 'inertial').const('q', 'inertial')
    d.const('r', 'sd').const('s', 'sd').const('e', 'sd').const('a', 'exo')
    d.caused(('r', 'true'), Imp(P('p'), P('q')))
    d.default(('r', 'false'))
    d.caused(('s', 'true'), Nt(And(P('p'), P('q'))))
    d.default(('s', 'false'))
    d.caused(('e', 'true'), Iff(P('p'), P('q')))
    d.default(('e', 'false'))
    d.causes(A('a'), ('q', 'true'), P('p'))
    return d

# 18 exogenous c if G (action), inertial c if G (simple fluent)
@domain('d18_cond_exo_inertial', """
:- constants p :: simpleFluent; g :: inertialFluent; a :: action; tg :: exogenousAction.
inertial p if g.
exogenous a if g.
default -a.
caused -p after -g.
a causes p.
tg causes -g.
""", [Q_ALL, ('1', '0: -p & g; maxstep: p', [(0, And(Neg('p'), P('g'))), ('max', P('p'))])])
def _():
    d = Domain('d18')
    d.const('p', 'simple').const('g', 'inertial').const('a', 'action').const('tg', 'exo')
    d.inertial('p', P('g'))
    d.exogenous('a', P('g'))
    d.default(('a', 'false'))
    d.caused(('p', 'false'), TRUE, after=Neg('g'))
    d.causes(A('a'), ('p', 'true'))
    d.causes(A('tg'), ('g', 'false'))
    return d

# 19 default ... after, fluent dynamic laws with if and after parts
@domain('d19_default_after', """
:- constants q, p :: simpleFluent; w :: inertialFluent; a :: exogenousAction.
default q after a.
caused -q after -a & q.
caused q after -a & -q.
caused p if w after a.
caused -p if -w.
caused -p after -a.
a causes w if -w.
""", [Q_ALL, ('1', '1: q & p', [(1, And(P('q'), P('p')))], (1, 2, 3))])
def _():
    d = Domain('d19')
    d.const('q', 'simple').const('p', 'simple').const('w', 'inertial').const('a', 'exo')
    d.default(('q', 'true'), TRUE, after=A('a'))
    d.caused(('q', 'false'), TRUE, after=And(Neg('a'), P('q')))
    d.caused(('q', 'true'), TRUE, after=And(Neg('a'), Neg('q')))
    d.caused(('p', 'true'), P('w'), after=A('a'))
    d.caused(('p', 'false'), Neg('w'))
    d.caused(('p', 'false'), TRUE, after=Neg('a'))
    d.causes(A('a'), ('w', 'true'), Neg('w'))
    return d

# 20 queries: middle stamps, maxstep-1, stamped subformulas, actions in queries
@domain('d20_queries', """
:- constants p, q :: inertialFluent; a, b :: exogenousAction.
a causes p if -p.
a causes -p if p.
b causes q.
""", [Q_ALL,
      ('1', '1: p & -q; maxstep-1: -a', [(1, And(P('p'), Neg('q'))), (('max', -1), Neg('a'))], (2, 3)),
      ('2', '(0: p) <-> (maxstep: p)', [(0, Iff(At(0, P('p')), At('max', P('p'))))]),
      ('3', '0: a ->> b; 1: b ++ -q', [(0, Imp(A('a'), A('b'))), (1, Or(A('b'), Neg('q')))], (2, 3)),
      ('4', '0: -(a & b) & -p; maxstep: p & q', [(0, And(Nt(And(A('a'), A('b'))), Neg('p'))), ('max', And(P('p'), P('q')))], (1, 2, 3)),
      ('5', '0: a', [(0, A('a'))], (0, 1))])
def _():
    d = Domain('d20')
    d.const('p', 'inertial').const('q', 'inertial').const('a', 'exo').const('b', 'exo')
    d.causes(A('a'), ('p', 'true'), Neg('p'))
    d.causes(A('a'), ('p', 'false'), P('p'))
    d.causes(A('b'), ('q', 'true'))
    return d

# 21 attribute of an action
@domain('d21_attribute', """
:- sorts place.
:- objects l1, l2, l3 :: place.
:- variables P :: place.
:- constants at :: inertialFluent(place); move :: exogenousAction;
   dest :: attribute(place) of move.
move causes at=P if dest=P.
nonexecutable move if dest=P & at=P.
""", [Q_ALL, ('1', '0: at=l1; maxstep: at=l3', [(0, A('at', 'l1')), ('max', A('at', 'l3'))])])
def _():
    d = Domain('d21')
    d.const('at', 'inertial', ['l1', 'l2', 'l3']).const('move', 'exo')
    d.const('dest', 'attr', ['l1', 'l2', 'l3', 'none'], of='move')
    for P_ in ('l1', 'l2', 'l3'):
        d.causes(A('dest', P_), ('at', P_))      # move causes at=P if dest=P
        d.laws[-1] = ('dynamic', ('at', P_), TRUE, And(A('move'), A('dest', P_)))
        d.nonexecutable(A('move'), And(A('dest', P_), A('at', P_)))
    return d

# 22 multivalued exogenous action (no none), multivalued inertial fluent
@domain('d22_mv_action', """
:- sorts shade >> color.
:- objects r, g :: color; b :: shade.
:- variables C :: color.
:- constants col :: inertialFluent(shade); sel :: exogenousAction(color).
sel=C causes col=C.
nonexecutable sel=r if col=g.
""", [Q_ALL, ('1', '0: col=b; maxstep: col=g', [(0, A('col', 'b')), ('max', A('col', 'g'))])])
def _():
    d = Domain('d22')
    d.const('col', 'inertial', ['r', 'g', 'b']).const('sel', 'exo', ['r', 'g'])
    for C in 'rg':
        d.causes(A('sel', C), ('col', C))
    d.nonexecutable(A('sel', 'r'), A('col', 'g'))
    return d

# 23 s+none fluent, actions with arguments
@domain('d23_none', """
:- sorts agent.
:- objects ann, bob :: agent.
:- variables X :: agent.
:- constants holder :: inertialFluent(agent+none); grab(agent) :: exogenousAction;
   drop :: exogenousAction.
grab(X) causes holder=X.
nonexecutable grab(X) if holder\\=none.
nonexecutable grab(ann) & grab(bob).
drop causes holder=none.
nonexecutable drop if holder=none.
nonexecutable drop & grab(X).
""", [Q_ALL, ('1', '0: holder=none; maxstep: holder=bob', [(0, A('holder', 'none')), ('max', A('holder', 'bob'))])])
def _():
    d = Domain('d23')
    d.const('holder', 'inertial', ['ann', 'bob', 'none'])
    d.const('grab(ann)', 'exo').const('grab(bob)', 'exo').const('drop', 'exo')
    for X in ('ann', 'bob'):
        d.causes(A(f'grab({X})'), ('holder', X))
        d.nonexecutable(A(f'grab({X})'), Nt(A('holder', 'none')))
        d.nonexecutable(And(A('drop'), A(f'grab({X})')))
    d.nonexecutable(And(A('grab(ann)'), A('grab(bob)')))
    d.causes(A('drop'), ('holder', 'none'))
    d.nonexecutable(A('drop'), A('holder', 'none'))
    return d

# 24 quantifiers in bodies
@domain('d24_quant', """
:- sorts lamp.
:- objects l1, l2 :: lamp.
:- variables L :: lamp.
:- constants on(lamp) :: inertialFluent; allon, someon :: sdFluent; sw(lamp) :: exogenousAction.
caused allon if [/\\L | on(L)].
default -allon.
caused someon if [\\/L | on(L)].
default -someon.
sw(L) causes on(L).
""", [Q_ALL, ('1', '0: -someon; maxstep: allon', [(0, Neg('someon')), ('max', P('allon'))])], ns=(0, 1, 2))
def _():
    d = Domain('d24')
    d.const('on(l1)', 'inertial').const('on(l2)', 'inertial')
    d.const('allon', 'sd').const('someon', 'sd')
    d.const('sw(l1)', 'exo').const('sw(l2)', 'exo')
    d.caused(('allon', 'true'), And(P('on(l1)'), P('on(l2)')))
    d.default(('allon', 'false'))
    d.caused(('someon', 'true'), Or(P('on(l1)'), P('on(l2)')))
    d.default(('someon', 'false'))
    for L in ('l1', 'l2'):
        d.causes(A(f'sw({L})'), (f'on({L})', 'true'))
    return d

# 25 caused false with if and after, always with an action
@domain('d25_false_laws', """
:- constants p, q :: inertialFluent; a, b :: exogenousAction.
a causes p.
b causes q.
caused false if p after a & q.
always a ->> -q.
never p & q & -a.
""", [Q_ALL])
def _():
    d = Domain('d25')
    d.const('p', 'inertial').const('q', 'inertial').const('a', 'exo').const('b', 'exo')
    d.causes(A('a'), ('p', 'true'))
    d.causes(A('b'), ('q', 'true'))
    d.caused(None, P('p'), after=And(A('a'), P('q')))
    d.always(Imp(A('a'), Neg('q')))
    d.impossible(And(P('p'), P('q'), Neg('a')))
    return d

# 26 default for an action with a condition
@domain('d26_default_action_if', """
:- constants p :: inertialFluent; a :: action; t :: exogenousAction.
default a if p.
default -a.
a causes -p.
t causes p.
""", [Q_ALL, ('1', '0: p; 1: p', [(0, P('p')), (1, P('p'))], (1, 2))])
def _():
    d = Domain('d26')
    d.const('p', 'inertial').const('a', 'action').const('t', 'exo')
    d.default(('a', 'true'), P('p'))
    d.default(('a', 'false'))
    d.causes(A('a'), ('p', 'false'))
    d.causes(A('t'), ('p', 'true'))
    return d

# 27 sdFluent and action without laws: no models
@domain('d27_uncaused', """
:- constants s :: sdFluent; p :: inertialFluent.
""", [Q_ALL], ns=(0, 1))
def _():
    d = Domain('d27')
    d.const('s', 'sd').const('p', 'inertial')
    return d

@domain('d27b_uncaused_action', """
:- constants b :: action; p :: inertialFluent.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('d27b')
    d.const('b', 'action').const('p', 'inertial')
    return d

# 28 conflicting effects on a multivalued fluent
@domain('d28_conflict', """
:- sorts v.
:- objects 1..3 :: v.
:- constants c :: inertialFluent(v); a, b :: exogenousAction.
a causes c=1.
b causes c=2.
caused c=3 if c=3 after c=1.
""", [Q_ALL, ('1', '0: c=1; maxstep: c=1', [(0, A('c', '1')), ('max', A('c', '1'))])])
def _():
    d = Domain('d28')
    d.const('c', 'inertial', ['1', '2', '3']).const('a', 'exo').const('b', 'exo')
    d.causes(A('a'), ('c', '1'))
    d.causes(A('b'), ('c', '2'))
    d.caused(('c', '3'), A('c', '3'), after=A('c', '1'))
    return d

# 29 noconcurrency
@domain('d29_noconc', """
:- constants p, q :: inertialFluent; a, b, c :: exogenousAction.
a causes p.
b causes q.
c causes -p.
noconcurrency.
""", [Q_ALL, ('1', '0: -p & -q; maxstep: p & q', [(0, And(Neg('p'), Neg('q'))), ('max', And(P('p'), P('q')))])])
def _():
    d = Domain('d29')
    d.const('p', 'inertial').const('q', 'inertial')
    for x in 'abc':
        d.const(x, 'exo')
    d.causes(A('a'), ('p', 'true'))
    d.causes(A('b'), ('q', 'true'))
    d.causes(A('c'), ('p', 'false'))
    d.noconcurrency()
    return d

# 30 static law on an inertial fluent (restricts the initial state too), default on inertial
@domain('d30_static_on_inertial', """
:- constants p, r :: inertialFluent; q :: inertialFluent; a :: exogenousAction.
caused r if p.
default -q.
a causes p.
a causes q.
""", [Q_ALL, ('1', '0: p & -r', [(0, And(P('p'), Neg('r')))]),
      ('2', '0: q; maxstep: q', [(0, P('q')), ('max', P('q'))])])
def _():
    d = Domain('d30')
    d.const('p', 'inertial').const('r', 'inertial').const('q', 'inertial').const('a', 'exo')
    d.caused(('r', 'true'), P('p'))
    d.default(('q', 'false'))
    d.causes(A('a'), ('p', 'true'))
    d.causes(A('a'), ('q', 'true'))
    return d
