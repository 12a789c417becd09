"""Fifth batch: self-supporting loops of many shapes (the translation writes positive bodies where it
believes no loop exists, and `not not` elsewhere, so every loop shape must be detected)."""
from bruteforce import *
from domains import domain, Q_ALL


@domain('l01_loop_cmp', """
:- sorts v.
:- objects 0..1 :: v.
:- constants c, d :: sdFluent(v); s :: sdFluent; p :: inertialFluent.
caused s if c=d.
default -s.
caused d=1 if s & c=1.
default d=0.
caused c=1 if p.
default c=0.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('l01')
    d.const('c', 'sd', ['0', '1']).const('d', 'sd', ['0', '1']).const('s', 'sd').const('p', 'inertial')
    d.caused(('s', 'true'), CEq('c', 'd'))
    d.default(('s', 'false'))
    d.caused(('d', '1'), And(P('s'), A('c', '1')))
    d.default(('d', '0'))
    d.caused(('c', '1'), P('p'))
    d.default(('c', '0'))
    return d


@domain('l02_loop_neg_heads', """
:- constants p, q :: sdFluent.
caused -p if -q.
caused -q if -p.
default p.
default q.
""", [Q_ALL], ns=(0, 1))
def _():
    d = Domain('l02')
    d.const('p', 'sd').const('q', 'sd')
    d.caused(('p', 'false'), Neg('q'))
    d.caused(('q', 'false'), Neg('p'))
    d.default(('p', 'true'))
    d.default(('q', 'true'))
    return d


@domain('l03_loop_actions', """
:- constants b, c :: action; p :: inertialFluent.
caused b if c.
caused c if b.
default -b.
default -c.
b causes p.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('l03')
    d.const('b', 'action').const('c', 'action').const('p', 'inertial')
    d.caused(('b', 'true'), A('c'))
    d.caused(('c', 'true'), A('b'))
    d.default(('b', 'false'))
    d.default(('c', 'false'))
    d.causes(A('b'), ('p', 'true'))
    return d


@domain('l04_loop_rigid', """
:- constants k, j :: rigid; p :: inertialFluent.
caused k if j.
caused j if k.
default -k.
default -j.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('l04')
    d.const('k', 'rigid').const('j', 'rigid').const('p', 'inertial')
    d.caused(('k', 'true'), A('j'))
    d.caused(('j', 'true'), A('k'))
    d.default(('k', 'false'))
    d.default(('j', 'false'))
    return d


@domain('l05_loop_disj', """
:- constants p, q :: sdFluent; r :: inertialFluent.
caused p if q ++ r.
caused q if p.
default -p.
default -q.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('l05')
    d.const('p', 'sd').const('q', 'sd').const('r', 'inertial')
    d.caused(('p', 'true'), Or(P('q'), P('r')))
    d.caused(('q', 'true'), P('p'))
    d.default(('p', 'false'))
    d.default(('q', 'false'))
    return d


@domain('l06_loop_quant', """
:- sorts item.
:- objects i1, i2 :: item.
:- variables X :: item.
:- constants p :: sdFluent; q(item) :: sdFluent.
caused p if [\\/X | q(X)].
caused q(X) if p.
default -p.
default -q(X).
""", [Q_ALL], ns=(0, 1))
def _():
    d = Domain('l06')
    d.const('p', 'sd').const('q(i1)', 'sd').const('q(i2)', 'sd')
    d.caused(('p', 'true'), Or(P('q(i1)'), P('q(i2)')))
    for X in ('i1', 'i2'):
        d.caused((f'q({X})', 'true'), P('p'))
        d.default((f'q({X})', 'false'))
    d.default(('p', 'false'))
    return d


@domain('l07_loop_imp_iff', """
:- constants p, q, e :: sdFluent; r :: inertialFluent.
caused p if -q ->> r.
caused q if p.
caused e if (e <-> r) & p.
default -p.
default -q.
default -e.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('l07')
    d.const('p', 'sd').const('q', 'sd').const('e', 'sd').const('r', 'inertial')
    d.caused(('p', 'true'), Imp(Neg('q'), P('r')))
    d.caused(('q', 'true'), P('p'))
    d.caused(('e', 'true'), And(Iff(P('e'), P('r')), P('p')))
    d.default(('p', 'false'))
    d.default(('q', 'false'))
    d.default(('e', 'false'))
    return d


@domain('l08_loop_unless', """
:- constants p, q :: sdFluent; r :: inertialFluent.
caused p if q unless ab1.
caused q if p.
default -p.
default -q.
caused ab1 if r.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('l08')
    d.const('p', 'sd').const('q', 'sd').const('r', 'inertial').const('ab1', 'sd')
    d.caused(('p', 'true'), And(P('q'), Neg('ab1')))
    d.caused(('q', 'true'), P('p'))
    d.default(('p', 'false'))
    d.default(('q', 'false'))
    d.default(('ab1', 'false'))
    d.caused(('ab1', 'true'), P('r'))
    return d


@domain('l09_loop_mv_self', """
:- sorts v.
:- objects 0..2 :: v.
:- constants c, e :: sdFluent(v).
caused c=1 if c=1 ++ c=2.
default c=0.
caused e=2 if e\\=0.
default e=0.
""", [Q_ALL], ns=(0, 1))
def _():
    d = Domain('l09')
    d.const('c', 'sd', ['0', '1', '2']).const('e', 'sd', ['0', '1', '2'])
    d.caused(('c', '1'), Or(A('c', '1'), A('c', '2')))
    d.default(('c', '0'))
    d.caused(('e', '2'), Nt(A('e', '0')))
    d.default(('e', '0'))
    return d


@domain('l10_loop_inertial', """
:- constants p, q :: inertialFluent; a :: exogenousAction.
caused p if q.
caused q if p.
a causes -p.
a causes -q.
""", [Q_ALL, ('1', '0: -p; maxstep: p', [(0, Neg('p')), ('max', P('p'))])], ns=(0, 1, 2, 3))
def _():
    d = Domain('l10')
    d.const('p', 'inertial').const('q', 'inertial').const('a', 'exo')
    d.caused(('p', 'true'), P('q'))
    d.caused(('q', 'true'), P('p'))
    d.causes(A('a'), ('p', 'false'))
    d.causes(A('a'), ('q', 'false'))
    return d


@domain('l11_loop_dynamic_if', """
:- constants p, q :: simpleFluent; a :: exogenousAction.
caused p if q after a.
caused q if p after a.
caused -p after -a.
caused -q after -a.
default -p.
default -q.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('l11')
    d.const('p', 'simple').const('q', 'simple').const('a', 'exo')
    d.caused(('p', 'true'), P('q'), after=A('a'))
    d.caused(('q', 'true'), P('p'), after=A('a'))
    d.caused(('p', 'false'), TRUE, after=Neg('a'))
    d.caused(('q', 'false'), TRUE, after=Neg('a'))
    d.default(('p', 'false'))
    d.default(('q', 'false'))
    return d


@domain('l12_loop_action_fluent_cond', """
:- constants b :: action; c :: action; p :: inertialFluent; t :: exogenousAction.
caused b if c & p.
caused c if b ++ t.
default -b.
default -c.
""", [Q_ALL], ns=(0, 1, 2))
def _():
    d = Domain('l12')
    d.const('b', 'action').const('c', 'action').const('p', 'inertial').const('t', 'exo')
    d.caused(('b', 'true'), And(A('c'), P('p')))
    d.caused(('c', 'true'), Or(A('b'), A('t')))
    d.default(('b', 'false'))
    d.default(('c', 'false'))
    return d


@domain('l13_loop_rigid_cmp', """
:- sorts v.
:- objects 0..1 :: v.
:- constants k, j :: rigid(v); s :: rigid.
caused s if k=j.
caused j=1 if s & k=1.
default -s.
default j=0.
exogenous k.
""", [Q_ALL], ns=(0, 1))
def _():
    d = Domain('l13')
    d.const('k', 'rigid', ['0', '1']).const('j', 'rigid', ['0', '1']).const('s', 'rigid')
    d.caused(('s', 'true'), CEq('k', 'j'))
    d.caused(('j', '1'), And(A('s'), A('k', '1')))
    d.default(('s', 'false'))
    d.default(('j', '0'))
    d.exogenous('k')
    return d


@domain('l14_loop_possibly', """
:- constants p, q :: sdFluent; r :: inertialFluent.
possibly caused p if q.
caused q if p & r.
default -p.
default -q.
""", [Q_ALL], ns=(0, 1))
def _():
    d = Domain('l14')
    d.const('p', 'sd').const('q', 'sd').const('r', 'inertial')
    d.default(('p', 'true'), P('q'))
    d.caused(('q', 'true'), And(P('p'), P('r')))
    d.default(('p', 'false'))
    d.default(('q', 'false'))
    return d
