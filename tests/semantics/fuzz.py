"""Random tiny C+ domains, generated both as .cp text and as bruteforce.Domain data.
gen(seed) -> (name, cp_text, build, queries) in the format of domains.DOMAINS."""
import random
from bruteforce import *

BOOLF = ['p', 'q', 's']          # p inertial, q simple or inertial, s sdFluent (default -s)
MV = ('c', ['0', '1', '2'])        # c inertial multivalued
ACTS = ['a', 'b']                 # exogenous
NXA = 'x'                         # non-exogenous action, default -x


class G:
    def __init__(self, rnd, with_mv, with_x):
        self.r = rnd
        self.mv = with_mv
        self.x = with_x

    def atom(self, acts):
        r = self.r
        opts = ['f'] * 3 + (['m', 'cmp'] if self.mv else []) + (['a'] * 2 if acts else [])
        k = r.choice(opts)
        if k == 'f':
            c = r.choice(BOOLF)
            return self.lit(c)
        if k == 'a':
            c = r.choice(ACTS + ([NXA] if self.x else []))
            return self.lit(c)
        if k == 'm':
            v = r.choice(MV[1])
            if r.random() < 0.3:
                return ('not', A('c', v)), f'c\\={v}'
            return A('c', v), f'c={v}'
        # constant comparison: c against itself is boring; compare c with a rigid-free trick:
        # use comparison of c with c at previous step is not expressible; compare c with d.
        if r.random() < 0.5:
            return CEq('c', 'd'), 'c=d'
        return CEq('c', 'd', '!='), 'c\\=d'

    def lit(self, c):
        if self.r.random() < 0.4:
            return A(c, 'false'), f'-{c}'
        return A(c), c

    def formula(self, depth, acts):
        r = self.r
        if depth <= 0 or r.random() < 0.35:
            if r.random() < 0.04:
                return (TRUE, 'true') if r.random() < 0.5 else (FALSE, 'false')
            return self.atom(acts)
        k = r.choice(['and', 'or', 'not', 'imp', 'iff', 'and', 'or'])
        if k == 'not':
            f, s = self.formula(depth - 1, acts)
            return Nt(f), f'-({s})'
        f1, s1 = self.formula(depth - 1, acts)
        f2, s2 = self.formula(depth - 1, acts)
        op = {'and': '&', 'or': '++', 'imp': '->>', 'iff': '<->'}[k]
        node = {'and': lambda: And(f1, f2), 'or': lambda: Or(f1, f2), 'imp': lambda: Imp(f1, f2),
                'iff': lambda: Iff(f1, f2)}[k]()
        return node, f'({s1} {op} {s2})'


def shared_law(k, g, fhead, actf):
    """The law kinds both generators draw, as (.cp line, law data); None for a kind of the
    caller's own. `fhead(dynamic)` and `actf()` give a head and an action formula, as pairs of
    data and text."""
    if k == 'static':
        (h, hs), (f, fs) = fhead(False), g.formula(2, False)
        return f'caused {hs} if {fs}.', ('caused', h, f, None)
    elif k == 'dyn':
        (h, hs), (f, fs), (a, as_) = fhead(True), g.formula(1, False), g.formula(2, True)
        return f'caused {hs} if {fs} after {as_}.', ('caused', h, f, a)
    elif k == 'causes':
        (a, as_), (h, hs), (f, fs) = actf(), fhead(True), g.formula(2, False)
        return f'{as_} causes {hs} if {fs}.', ('caused', h, TRUE, And(a, f))
    elif k == 'may':
        (a, as_), (h, hs), (f, fs) = actf(), fhead(True), g.formula(1, False)
        return f'{as_} may cause {hs} if {fs}.', ('caused', h, A(*h), And(a, f))
    elif k == 'nonexec':
        (a, as_), (f, fs) = actf(), g.formula(2, False)
        return f'nonexecutable {as_} if {fs}.', ('caused', None, TRUE, And(a, f))
    elif k == 'constraint':
        f, fs = g.formula(2, False)
        return f'constraint {fs}.', ('caused', None, Nt(f), None)
    elif k == 'constraint_after':
        (f, fs), (a, as_) = g.formula(1, False), g.formula(2, True)
        return f'constraint {fs} after {as_}.', ('caused', None, Nt(f), a)
    elif k == 'default':
        (h, hs), (f, fs) = fhead(False), g.formula(2, False)
        return f'default {hs} if {fs}.', ('default', h, f, None)
    elif k == 'always':
        f, fs = g.formula(2, True)
        return f'always {fs}.', ('caused', None, TRUE, Nt(f))
    elif k == 'default_after':
        (h, hs), (f, fs), (a, as_) = fhead(True), g.formula(1, False), g.formula(1, True)
        return f'default {hs} if {fs} after {as_}.', ('default', h, f, a)
    return None


def add_laws(d, laws):
    """The generated laws into the evaluator's domain."""
    for kind, h, f, a in laws:
        if kind == 'caused':
            d.caused(h, f, a)
        else:
            d.default(h, f, a)


def mixed_item(g, r):
    """A query item joining a formula at 0 and one at maxstep: (.cp text, evaluator item)."""
    (f1, s1), (f2, s2) = g.formula(1, False), g.formula(1, False)
    op = r.choice(['&', '++', '->>', '<->'])
    node = {'&': And, '++': Or, '->>': Imp, '<->': Iff}[op](At(0, f1), At('max', f2))
    return f'((0: {s1}) {op} (maxstep: {s2}))', (0, node)


def gen(seed):
    r = random.Random(seed)
    with_mv = r.random() < 0.5
    with_x = r.random() < 0.5
    qkind = r.choice(['simple', 'inertial', 'inertial'])
    g = G(r, with_mv, with_x)
    decl = [f'p :: inertialFluent', f'q :: {qkind}Fluent', 's :: sdFluent']
    if with_mv:
        decl += ['c :: inertialFluent(val)', 'd :: sdFluent(val)']
    decl += ['a, b :: exogenousAction']
    if with_x:
        decl += ['x :: action']
    head = ''
    if with_mv:
        head = ':- sorts val.\n:- objects 0..2 :: val.\n'
    lines = [head + ':- constants ' + '; '.join(decl) + '.', 'default -s.']
    laws = [('default', ('s', 'false'), TRUE, None)]
    if with_mv:
        lines.append('default d=0.')
        laws.append(('default', ('d', '0'), TRUE, None))
        # d copies c when s holds, else 0 by default
        lines.append('caused d=1 if c=1 & s.')
        laws.append(('caused', ('d', '1'), And(A('c', '1'), A('s')), None))
    if with_x:
        lines.append('default -x.')
        laws.append(('default', ('x', 'false'), TRUE, None))
    if qkind == 'simple':
        # keep q caused most of the time
        lines.append('caused q if q after q ++ a.')
        laws.append(('caused', ('q', 'true'), A('q'), Or(A('q'), A('a'))))
        lines.append('caused -q after -q & -a.')
        laws.append(('caused', ('q', 'false'), TRUE, And(A('q', 'false'), A('a', 'false'))))

    def fhead(dynamic):
        cs = ['p', 'q'] if dynamic else ['p', 'q', 's']
        if with_mv and r.random() < 0.3:
            v = r.choice(MV[1])
            return ('c', v), f'c={v}'
        c = r.choice(cs)
        if r.random() < 0.5:
            return (c, 'false'), f'-{c}'
        return (c, 'true'), c

    def ahead():
        c = r.choice(ACTS + ([NXA] if with_x else []))
        if r.random() < 0.3:
            return (c, 'false'), f'-{c}'
        return (c, 'true'), c

    def actf():
        opts = ACTS + ([NXA] if with_x else [])
        c = r.choice(opts)
        f, s = (A(c), c)
        if r.random() < 0.3:
            c2 = r.choice([o for o in opts if o != c])
            return And(f, A(c2)), f'{s} & {c2}'
        return f, s

    nlaws = r.randint(2, 4)
    for _ in range(nlaws):
        k = r.choice(['static', 'dyn', 'causes', 'causes', 'may', 'nonexec', 'constraint',
                      'constraint_after', 'default', 'action_static', 'always', 'possibly',
                      'exo_if', 'inertial_if', 'default_after'])
        shared = shared_law(k, g, fhead, actf)
        if shared:
            lines.append(shared[0])
            laws.append(shared[1])
        elif k == 'action_static':
            (h, hs), (f, fs) = ahead(), g.formula(2, True)
            lines.append(f'caused {hs} if {fs}.')
            laws.append(('caused', h, f, None))
        elif k == 'possibly':
            (h, hs), (f, fs) = (ahead() if r.random() < 0.5 else fhead(False)), g.formula(2, r.random() < 0.5)
            if h[0] not in ACTS + [NXA]:
                f, fs = g.formula(2, False)
            lines.append(f'possibly caused {hs} if {fs}.')
            laws.append(('default', h, f, None))
        elif k == 'exo_if':
            c = r.choice([NXA] if with_x else ['s'])
            f, fs = g.formula(1, c == NXA)
            lines.append(f'exogenous {c} if {fs}.')
            for v in BOOL:
                laws.append(('default', (c, v), f, None))
        elif k == 'inertial_if':
            c = 'q'
            f, fs = g.formula(1, True)
            lines.append(f'inertial {c} if {fs}.')
            for v in BOOL:
                laws.append(('default', (c, v), TRUE, And(A(c, v), f)))

    def build():
        d = Domain(f'fz{seed}')
        d.const('p', 'inertial').const('q', qkind).const('s', 'sd')
        if with_mv:
            d.const('c', 'inertial', MV[1]).const('d', 'sd', MV[1])
        d.const('a', 'exo').const('b', 'exo')
        if with_x:
            d.const('x', 'action')
        add_laws(d, laws)
        return d

    # queries
    queries = [('0', '', [], (0, 1, 2))]
    for qi in range(1, 3):
        items_cp, items_py = [], []
        for _ in range(r.randint(1, 2)):
            st = r.choice([0, 'max', 1, 'mixed'])
            if st == 'mixed':
                cp, py = mixed_item(g, r)
                items_cp.append(cp)
                items_py.append(py)
            else:
                f, fs = g.formula(1, st != 'max' and r.random() < 0.3)
                stc = 'maxstep' if st == 'max' else str(st)
                items_cp.append(f'{stc}: {fs}')
                items_py.append((st, f))
        ns = (1, 2) if any(s == 1 for s, _ in items_py) else (0, 1, 2)
        # items with actions at `0:` need n >= 1
        queries.append((str(qi), '; '.join(items_cp), items_py, ns))
    return f'fz{seed:04d}', '\n'.join(lines) + '\n', build, queries
