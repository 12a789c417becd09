"""Fourth batch: additive fluents (one increment law per action), unconditional nonexecutable laws
(the translation may prune choices), comma conjunction, `&&` and `|` in queries, includes."""
import itertools, os
from bruteforce import *
from domains import domain, Q_ALL
from harness import WORK


# h01 additive fluent, each action contributes through one law; next = old + sum, must be in range
@domain('h01_additive', """
:- maxAdditive :: 3.
:- sorts amt.
:- objects 0..3 :: amt.
:- constants level :: additiveFluent(amt); p :: inertialFluent; put1, put2, take :: exogenousAction.
put1 increments level by 1.
put2 increments level by 2 if p.
take decrements level by 1.
take causes -p.
""", [Q_ALL, ('1', '0: level=0; maxstep: level=3', [(0, A('level', '0')), ('max', A('level', '3'))])],
        ns=(0, 1, 2))
def _():
    d = Domain('h01')
    d.const('level', 'simple', ['0', '1', '2', '3']).const('p', 'inertial')
    d.const('put1', 'exo').const('put2', 'exo').const('take', 'exo')
    d.causes(A('take'), ('p', 'false'))
    for v in range(4):
        for p1, p2, tk, pv in itertools.product(BOOL, BOOL, BOOL, BOOL):
            s = v + (p1 == 'true') + 2 * (p2 == 'true' and pv == 'true') - (tk == 'true')
            cond = And(A('level', str(v)), A('put1', p1), A('put2', p2), A('take', tk), A('p', pv))
            if 0 <= s <= 3:
                d.caused(('level', str(s)), TRUE, after=cond)
            else:
                d.caused(None, TRUE, after=cond)
    return d


# h02 unconditional nonexecutable laws on single actions (all values of a choice ruled out or forced)
@domain('h02_static_nonexec', """
:- sorts v.
:- objects 0..2 :: v.
:- variables V :: v.
:- constants p :: inertialFluent; a, b, e :: exogenousAction; m :: exogenousAction(v); x :: action.
nonexecutable a.
nonexecutable -b.
nonexecutable m=V where V > 1.
nonexecutable m=0 if p.
default x.
nonexecutable x if -p.
b causes p if -p.
e causes -p.
nonexecutable e & m=1.
""", [Q_ALL, ('1', '0: p; 1: -p', [(0, P('p')), (1, Neg('p'))], (1, 2))], ns=(0, 1, 2))
def _():
    d = Domain('h02')
    d.const('p', 'inertial').const('a', 'exo').const('b', 'exo').const('e', 'exo')
    d.const('m', 'exo', ['0', '1', '2']).const('x', 'action')
    d.nonexecutable(A('a'))
    d.nonexecutable(A('b', 'false'))
    d.nonexecutable(A('m', '2'))
    d.nonexecutable(A('m', '0'), P('p'))
    d.default(('x', 'true'))
    d.nonexecutable(A('x'), Neg('p'))
    d.causes(A('b'), ('p', 'true'), Neg('p'))
    d.causes(A('e'), ('p', 'false'))
    d.nonexecutable(And(A('e'), A('m', '1')))
    return d


# h03 always / constraint with actions only, impossible with a where only, constraint on rigid only
@domain('h03_always_actions', """
:- sorts v.
:- objects 0..2 :: v.
:- variables V :: v.
:- constants c :: inertialFluent(v); k :: rigid(v); a, b :: exogenousAction.
exogenous k.
always a ++ b.
constraint k \\= 1.
impossible c=V where V = 2.
a causes c=0.
b causes c=1 if k=0.
""", [Q_ALL, ('1', '0: c=1; maxstep: c=0', [(0, A('c', '1')), ('max', A('c', '0'))])], ns=(0, 1, 2, 3))
def _():
    d = Domain('h03')
    d.const('c', 'inertial', ['0', '1', '2']).const('k', 'rigid', ['0', '1', '2'])
    d.const('a', 'exo').const('b', 'exo')
    d.exogenous('k')
    d.always(Or(A('a'), A('b')))
    d.constraint(Nt(A('k', '1')))
    d.impossible(A('c', '2'))
    d.causes(A('a'), ('c', '0'))
    d.causes(A('b'), ('c', '1'), A('k', '0'))
    return d


# h04 CCalc comma conjunction in laws and queries, && and | in queries
@domain('h04_commas', """
:- constants p, q, r :: inertialFluent; a, b :: exogenousAction.
a causes p if -q, -r.
b causes q if p.
caused r if p, q.
nonexecutable a, b.
""", [Q_ALL, ('1', '0: -p, -q, -r; maxstep: p && q', [(0, And(Neg('p'), Neg('q'), Neg('r'))), ('max', And(P('p'), P('q')))]),
      ('2', 'maxstep: r ++ -p', [('max', Or(P('r'), Neg('p')))])], ns=(0, 1, 2))
def _():
    d = Domain('h04')
    d.const('p', 'inertial').const('q', 'inertial').const('r', 'inertial').const('a', 'exo').const('b', 'exo')
    d.causes(A('a'), ('p', 'true'), And(Neg('q'), Neg('r')))
    d.causes(A('b'), ('q', 'true'), P('p'))
    d.caused(('r', 'true'), And(P('p'), P('q')))
    d.nonexecutable(And(A('a'), A('b')))
    return d


# h05 include: declarations in one file, laws in another
os.makedirs(WORK, exist_ok=True)
open(os.path.join(WORK, 'h05_decl.inc'), 'w').write("""
:- sorts place.
:- objects home, work :: place.
:- variables L :: place.
:- constants loc :: inertialFluent(place); go(place) :: exogenousAction; there :: sdFluent.
""")
@domain('h05_include', """
:- include 'h05_decl.inc'.
go(L) causes loc=L.
nonexecutable go(L) if loc=L.
nonexecutable go(home) & go(work).
caused there if loc=work.
default -there.
""", [Q_ALL, ('1', '0: -there; maxstep: there', [(0, Neg('there')), ('max', P('there'))])])
def _():
    d = Domain('h05')
    d.const('loc', 'inertial', ['home', 'work']).const('go(home)', 'exo').const('go(work)', 'exo').const('there', 'sd')
    for L in ('home', 'work'):
        d.causes(A(f'go({L})'), ('loc', L))
        d.nonexecutable(A(f'go({L})'), A('loc', L))
    d.nonexecutable(And(A('go(home)'), A('go(work)')))
    d.caused(('there', 'true'), A('loc', 'work'))
    d.default(('there', 'false'))
    return d


# h06 multivalued non-exogenous action with defaults and causes; exogenous with variables
@domain('h06_mv_action', """
:- sorts v; obj.
:- objects 0..2 :: v; o1, o2 :: obj.
:- variables V :: v; O :: obj.
:- constants speed :: action(v); hot(obj) :: inertialFluent; push(obj) :: action; go :: exogenousAction.
default speed=0.
caused speed=2 if go & hot(o1).
go causes speed=1 if -hot(o1).
exogenous push(O).
push(O) causes hot(O).
nonexecutable push(O) if speed=0.
""", [Q_ALL, ('1', '0: speed=2', [(0, A('speed', '2'))], (1, 2))], ns=(0, 1, 2))
def _():
    d = Domain('h06')
    d.const('speed', 'action', ['0', '1', '2']).const('hot(o1)', 'inertial').const('hot(o2)', 'inertial')
    d.const('push(o1)', 'action').const('push(o2)', 'action').const('go', 'exo')
    d.default(('speed', '0'))
    d.caused(('speed', '2'), And(A('go'), P('hot(o1)')))
    d.causes(A('go'), ('speed', '1'), Neg('hot(o1)'))
    for O in ('o1', 'o2'):
        d.exogenous(f'push({O})')
        d.causes(A(f'push({O})'), (f'hot({O})', 'true'))
        d.nonexecutable(A(f'push({O})'), A('speed', '0'))
    return d
