"""Seventh batch: explicit boolean sort, object constructors, action formulas with disjunction and
negation in `causes`, `unless` on `may cause`, a quantifier in `always`."""
from bruteforce import *
from domains import domain, Q_ALL


@domain('k01_boolean_sort', """
:- constants p :: inertialFluent(boolean); q :: sdFluent(boolean); a :: exogenousAction(boolean).
caused q=true if p=true.
default q=false.
a=true causes p=false.
""", [Q_ALL, ('1', '0: q; maxstep: -q', [(0, P('q')), ('max', Neg('q'))])], ns=(0, 1, 2))
def _():
    d = Domain('k01')
    d.const('p', 'inertial').const('q', 'sd').const('a', 'exo')
    d.caused(('q', 'true'), P('p'))
    d.default(('q', 'false'))
    d.causes(A('a'), ('p', 'false'))
    return d


@domain('k02_obj_constructors', """
:- sorts idx; peg.
:- objects 1..2 :: idx; pg(idx) :: peg.
:- variables I :: idx; G :: peg.
:- constants on(peg) :: inertialFluent; put(peg) :: exogenousAction; full :: sdFluent.
put(G) causes on(G).
nonexecutable put(pg(I)) if on(pg(I)).
caused full if [/\\G | on(G)].
default -full.
""", [Q_ALL, ('1', '0: -on(pg(1)); maxstep: full', [(0, Neg('on(pg(1))')), ('max', P('full'))])], ns=(0, 1, 2))
def _():
    d = Domain('k02')
    G = ['pg(1)', 'pg(2)']
    for g in G:
        d.const(f'on({g})', 'inertial')
    for g in G:
        d.const(f'put({g})', 'exo')
    d.const('full', 'sd')
    for g in G:
        d.causes(A(f'put({g})'), (f'on({g})', 'true'))
        d.nonexecutable(A(f'put({g})'), P(f'on({g})'))
    d.caused(('full', 'true'), And(*[P(f'on({g})') for g in G]))
    d.default(('full', 'false'))
    return d


@domain('k03_action_formulas', """
:- constants p, q :: inertialFluent; a, b :: exogenousAction.
a ++ b causes p.
-a & -b causes -p if q.
nonexecutable a ++ -b if -q.
a & b causes q if p.
""", [Q_ALL, ('1', '0: -p & -q', [(0, And(Neg('p'), Neg('q')))])], ns=(0, 1, 2))
def _():
    d = Domain('k03')
    d.const('p', 'inertial').const('q', 'inertial').const('a', 'exo').const('b', 'exo')
    d.causes(Or(A('a'), A('b')), ('p', 'true'))
    d.causes(And(Neg('a'), Neg('b')), ('p', 'false'), P('q'))
    d.nonexecutable(Or(A('a'), Neg('b')), Neg('q'))
    d.causes(And(A('a'), A('b')), ('q', 'true'), P('p'))
    return d


@domain('k04_maycause_unless', """
:- sorts dog.
:- objects rex, fido :: dog.
:- variables D :: dog.
:- constants wet(dog) :: inertialFluent; rain :: exogenousAction; ab(dog) :: abAction; cover(dog) :: exogenousAction.
rain may cause wet(D) unless ab(D).
caused ab(D) if cover(D).
always [\\/D | -cover(D)].
""", [Q_ALL, ('1', '0: -wet(rex) & -wet(fido); maxstep: wet(rex) & wet(fido)', [(0, And(Neg('wet(rex)'), Neg('wet(fido)'))), ('max', And(P('wet(rex)'), P('wet(fido)')))])],
        ns=(0, 1, 2))
def _():
    d = Domain('k04')
    D = ['rex', 'fido']
    for x in D:
        d.const(f'wet({x})', 'inertial')
    d.const('rain', 'exo')
    for x in D:
        d.const(f'ab({x})', 'ab')
    for x in D:
        d.const(f'cover({x})', 'exo')
    for x in D:
        d.may_cause(And(A('rain'), Neg(f'ab({x})')), (f'wet({x})', 'true'))
        d.caused((f'ab({x})', 'true'), A(f'cover({x})'))
    d.always(Or(*[Neg(f'cover({x})') for x in D]))
    return d
