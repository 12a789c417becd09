"""Random domains, second generator: more constants and comparison shapes.
Constants: p inertial; q simple|inertial; s sdFluent (default -s); c inertial(0..2);
d sdFluent(1..3) (default d=1); k rigid(0..2) (exogenous); a, b exogenous; m exogenousAction(0..2*)
(values 0,1,2,none); x action (default -x).
Atoms: literals, c=v, c\\=v, c=d, c\\=d, c>v, c<d, k=c, k\\=v, m=v, m=c, m\\=none.
Queries: items at 0, 1, maxstep, maxstep-1 and stamped comparisons (0: c) = (maxstep: c)."""
import random
from bruteforce import *
from fuzz import add_laws, mixed_item, shared_law

BOOLF = ['p', 'q', 's']
CV = ['0', '1', '2']
DV = ['1', '2', '3']
MV = ['0', '1', '2', 'none']


def cmpn(op, c1, c2):
    return ('cmp', op, ('c', c1, 0), ('c', c2, 0))


def cmpv(op, c1, v):
    return ('cmp', op, ('c', c1, 0), ('v', v))


class G:
    def __init__(self, r):
        self.r = r

    def lit(self, c):
        if self.r.random() < 0.4:
            return A(c, 'false'), f'-{c}'
        return A(c), c

    def atom(self, acts, rigid_only=False):
        r = self.r
        if rigid_only:
            v = r.choice(CV)
            return (A('k', v), f'k={v}') if r.random() < 0.6 else (Nt(A('k', v)), f'k\\={v}')
        opts = ['f', 'f', 'f', 'cv', 'cd', 'cgt', 'cltd', 'kc', 'kv'] + (['a', 'a', 'mv', 'mc', 'mn'] if acts else [])
        k = r.choice(opts)
        if k == 'f':
            return self.lit(r.choice(BOOLF))
        if k == 'a':
            return self.lit(r.choice(['a', 'b', 'x']))
        if k == 'cv':
            v = r.choice(CV)
            return (A('c', v), f'c={v}') if r.random() < 0.6 else (Nt(A('c', v)), f'c\\={v}')
        if k == 'cd':
            return (CEq('c', 'd'), 'c=d') if r.random() < 0.5 else (CEq('c', 'd', '!='), 'c\\=d')
        if k == 'cgt':
            v = r.choice(['0', '1'])
            return cmpv('>', 'c', v), f'c > {v}'
        if k == 'cltd':
            return cmpn('<', 'c', 'd'), 'c < d'
        if k == 'kc':
            return CEq('k', 'c'), 'k=c'
        if k == 'kv':
            v = r.choice(CV)
            return Nt(A('k', v)), f'k\\={v}'
        if k == 'mv':
            v = r.choice(CV)
            return A('m', v), f'm={v}'
        if k == 'mc':
            return CEq('m', 'c'), 'm=c'
        if k == 'mn':
            return Nt(A('m', 'none')), 'm\\=none'

    def formula(self, depth, acts, rigid_only=False):
        r = self.r
        if depth <= 0 or r.random() < 0.35:
            return self.atom(acts, rigid_only)
        k = r.choice(['and', 'or', 'not', 'imp', 'iff', 'and', 'or'])
        if k == 'not':
            f, s = self.formula(depth - 1, acts, rigid_only)
            return Nt(f), f'-({s})'
        f1, s1 = self.formula(depth - 1, acts, rigid_only)
        f2, s2 = self.formula(depth - 1, acts, rigid_only)
        op = {'and': '&', 'or': '++', 'imp': '->>', 'iff': '<->'}[k]
        node = {'and': And, 'or': Or, 'imp': Imp, 'iff': Iff}[k](f1, f2)
        return node, f'({s1} {op} {s2})'


def gen(seed):
    r = random.Random(seed)
    g = G(r)
    qkind = r.choice(['simple', 'inertial'])
    lines = [':- sorts val; dval.', ':- objects 0..2 :: val; 1..3 :: dval.',
             f':- constants p :: inertialFluent; q :: {qkind}Fluent; s :: sdFluent; c :: inertialFluent(val);'
             ' d :: sdFluent(dval); k :: rigid(val); a, b :: exogenousAction; m :: exogenousAction(val*);'
             ' x :: action.',
             'default -s.', 'default d=1.', 'exogenous k.', 'default -x.']
    laws = [('default', ('s', 'false'), TRUE, None), ('default', ('d', '1'), TRUE, None),
            ('default', ('x', 'false'), TRUE, None)]
    if qkind == 'simple':
        lines.append('caused q if q after q ++ a.')
        laws.append(('caused', ('q', 'true'), A('q'), Or(A('q'), A('a'))))
        lines.append('caused -q after -q & -a.')
        laws.append(('caused', ('q', 'false'), TRUE, And(A('q', 'false'), A('a', 'false'))))

    def fhead(dynamic):
        u = r.random()
        if u < 0.25:
            v = r.choice(CV)
            return ('c', v), f'c={v}'
        if u < 0.35 and not dynamic:
            v = r.choice(DV[1:])
            return ('d', v), f'd={v}'
        c = r.choice(['p', 'q'] if dynamic else ['p', 'q', 's', 's'])
        return ((c, 'false'), f'-{c}') if r.random() < 0.4 else ((c, 'true'), c)

    def ahead():
        u = r.random()
        if u < 0.3:
            v = r.choice(CV + ['none'])
            return ('m', v), f'm={v}'
        c = r.choice(['a', 'b', 'x', 'x'])
        return ((c, 'false'), f'-{c}') if r.random() < 0.3 else ((c, 'true'), c)

    def actf():
        u = r.random()
        if u < 0.25:
            v = r.choice(CV)
            f, s = A('m', v), f'm={v}'
        else:
            c = r.choice(['a', 'b', 'x'])
            f, s = A(c), c
        if r.random() < 0.3:
            c2 = r.choice(['a', 'b', 'x'])
            return And(f, A(c2)), f'{s} & {c2}'
        return f, s

    for _ in range(r.randint(2, 5)):
        k = r.choice(['static', 'static', 'dyn', 'causes', 'causes', 'may', 'nonexec', 'constraint',
                      'constraint_after', 'default', 'action_static', 'action_static', 'always',
                      'exo_fluent', 'rigid_static', 'default_after'])
        shared = shared_law(k, g, fhead, actf)
        if shared:
            lines.append(shared[0])
            laws.append(shared[1])
        elif k == 'action_static':
            (h, hs), (f, fs) = ahead(), g.formula(2, True)
            kw = r.choice(['caused', 'default'])
            lines.append(f'{kw} {hs} if {fs}.')
            laws.append(('caused' if kw == 'caused' else 'default', h, f, None))
        elif k == 'exo_fluent':
            c = r.choice(['p', 'c'])
            f, fs = g.formula(1, False)
            lines.append(f'exogenous {c} if {fs}.')
            for v in (BOOL if c == 'p' else CV):
                laws.append(('default', (c, v), f, None))
        elif k == 'rigid_static':
            f, fs = g.formula(1, False, rigid_only=True)
            lines.append(f'constraint {fs}.')
            laws.append(('caused', None, Nt(f), None))

    def build():
        d = Domain(f'fy{seed}')
        d.const('p', 'inertial').const('q', qkind).const('s', 'sd').const('c', 'inertial', CV)
        d.const('d', 'sd', DV).const('k', 'rigid', CV)
        d.const('a', 'exo').const('b', 'exo').const('m', 'exo', MV).const('x', 'action')
        d.exogenous('k')
        add_laws(d, laws)
        return d

    queries = [('0', '', [], (0, 1, 2))]
    for qi in range(1, 4):
        items_cp, items_py = [], []
        need = 0
        for _ in range(r.randint(1, 2)):
            st = r.choice([0, 1, 'max', ('max', -1), 'mixed', 'cmp'])
            if st == 'mixed':
                cp, py = mixed_item(g, r)
                items_cp.append(cp)
                items_py.append(py)
            elif st == 'cmp':
                c1, c2 = r.choice([('c', 'c'), ('c', 'd'), ('d', 'd')])
                op = r.choice(['=', '!='])
                items_cp.append(f"(0: {c1}) {'=' if op == '=' else chr(92) + '='} (maxstep: {c2})")
                items_py.append((0, ('cmp', op, ('c@', c1, 0), ('c@', c2, 'max'))))
            else:
                acts = st in (0, ('max', -1)) and r.random() < 0.4
                f, fs = g.formula(1, acts)
                stc = {'max': 'maxstep', ('max', -1): 'maxstep-1'}.get(st, str(st))
                items_cp.append(f'{stc}: {fs}')
                items_py.append((st, f))
                if st == 1 or st == ('max', -1) or acts:
                    need = max(need, 1 + (st == 1 and acts))
        ns = tuple(n for n in (0, 1, 2) if n >= need)
        queries.append((str(qi), '; '.join(items_cp), items_py, ns))
    return f'fy{seed:04d}', '\n'.join(lines) + '\n', build, queries
