"""Brute-force evaluator for definite C+ action descriptions, straight from the definition of
causal theories (Giunchiglia, Lee, Lifschitz, McCain, Turner 2004).

A description D with horizon n gives the causal theory D_n over constants c@t (fluents t=0..n,
actions t=0..n-1, rigid constants once).  An interpretation I is a model of D_n iff I is the
unique model of the reduct {F : (F <= G) in D_n, I |= G}; with atom heads this means: no head is
`false`, and for every constant c@t the set of heads about c@t is exactly {c@t = I(c@t)}.

No clingo.  Enumeration is exhaustive but layered (rigids, state 0, actions 0, state 1, ...), and
each ground rule / head condition is checked as soon as every constant it mentions is assigned.

Formulas (tuples), evaluated at a base time t:
  ('atom', c, v, dt)        c = v at time t+dt (dt = 0 or -1; ignored for rigid constants)
  ('cmp', op, t1, t2)       op in = != < > <= >= ; terms ('c', name, dt) | ('c@', name, stamp) | ('v', value)
  ('at', stamp, f)          f evaluated at absolute time stamp (int, 'max', or ('max', k) = maxstep+k)
  ('not', f) ('and', [..]) ('or', [..]) ('imp', a, b) ('iff', a, b)  ('true',) ('false',)
Laws:
  ('static', head, G)       head (c, v) or None (= false); at every t where all atoms exist
  ('dynamic', head, G, H)   head, G at t+1; H at t; t = 0..n-1
"""
import itertools

BOOL = ['true', 'false']
FLUENT_KINDS = {'simple', 'inertial', 'sd'}
ACTION_KINDS = {'exo', 'action', 'ab', 'attr'}


# ---------- formula helpers ----------
def A(c, v='true', dt=0):
    return ('atom', c, v, dt)

def P(c, dt=0):          # Boolean c at previous/current
    return ('atom', c, 'true', dt)

def Nt(f):
    return ('not', f)

def Neg(c, dt=0):
    return ('atom', c, 'false', dt)

def And(*fs):
    return ('and', list(fs))

def Or(*fs):
    return ('or', list(fs))

def Imp(a, b):
    return ('imp', a, b)

def Iff(a, b):
    return ('iff', a, b)

def CEq(c1, c2, op='='):
    return ('cmp', op, ('c', c1, 0), ('c', c2, 0))

def At(stamp, f):
    return ('at', stamp, f)

TRUE = ('true',)
FALSE = ('false',)


class Domain:
    def __init__(self, name):
        self.name = name
        self.consts = {}     # name -> (kind, values, extra)
        self.order = []
        self.laws = []
        self.extra_constraints = []   # python callables (I, n) -> bool, e.g. noconcurrency

    # declarations
    def const(self, name, kind, values=None, of=None):
        values = list(values) if values is not None else list(BOOL)
        self.consts[name] = (kind, values, of)
        self.order.append(name)
        if kind in ('simple', 'inertial'):
            pass  # initial state free: added at grounding
        if kind == 'inertial':
            for v in values:
                self.laws.append(('dynamic', (name, v), A(name, v), A(name, v)))
        if kind == 'exo':
            for v in values:
                self.laws.append(('static', (name, v), A(name, v)))
        if kind == 'ab':
            self.laws.append(('static', (name, 'false'), A(name, 'false')))
        if kind == 'attr':
            for v in values:
                self.laws.append(('static', (name, v), A(name, v)))
            # attr = none  <->  -of
            self.laws.append(('static', None, And(A(name, 'none'), A(of, 'true'))))
            self.laws.append(('static', None, And(Nt(A(name, 'none')), A(of, 'false'))))
        return self

    # law shorthands (head: (c, v) or None)
    def caused(self, head, G=TRUE, after=None):
        if after is None:
            self.laws.append(('static', head, G))
        else:
            self.laws.append(('dynamic', head, G, after))

    def default(self, head, G=TRUE, after=None):
        self.caused(head, And(A(*head), G), after)

    def causes(self, act, head, G=TRUE):
        """act (formula) causes head if G; head fluent -> dynamic; head action -> static."""
        if self.is_action(head[0]):
            self.laws.append(('static', head, And(act, G)))
        else:
            self.laws.append(('dynamic', head, TRUE, And(act, G)))

    def may_cause(self, act, head, G=TRUE):
        self.laws.append(('dynamic', head, A(*head), And(act, G)))

    def nonexecutable(self, act, G=TRUE):
        self.laws.append(('dynamic', None, TRUE, And(act, G)))

    def constraint(self, F, after=None):
        self.caused(None, Nt(F), after)

    def always(self, F):
        self.laws.append(('dynamic', None, TRUE, Nt(F)))

    def impossible(self, F):
        self.caused(None, F)

    def exogenous(self, c, G=TRUE):
        for v in self.consts[c][1]:
            self.default((c, v), G)

    def inertial(self, c, G=TRUE):
        for v in self.consts[c][1]:
            self.laws.append(('dynamic', (c, v), A(c, v), And(A(c, v), G)))

    def noconcurrency(self):
        acts = [c for c in self.order if self.consts[c][0] in ('exo',) and self.consts[c][1] == BOOL]
        for a, b in itertools.combinations(acts, 2):
            self.laws.append(('static', None, And(A(a), A(b))))

    # ---------- semantics ----------
    def kind(self, c):
        return self.consts[c][0]

    def is_action(self, c):
        return self.kind(c) in ACTION_KINDS

    def is_rigid(self, c):
        return self.kind(c) == 'rigid'

    def keys(self, n):
        ks = []
        for c in self.order:
            if self.is_rigid(c):
                ks.append((c, None))
            elif self.is_action(c):
                ks += [(c, t) for t in range(n)]
            else:
                ks += [(c, t) for t in range(n + 1)]
        return ks

    def key(self, c, t, n):
        if self.is_rigid(c):
            return (c, None)
        if self.is_action(c):
            return (c, t) if 0 <= t < n else None
        return (c, t) if 0 <= t <= n else None

    @staticmethod
    def stamp(s, n):
        if s == 'max':
            return n
        if isinstance(s, tuple):
            return n + s[1]
        return s

    def ground(self, f, t, n):
        """Formula at base time t -> ground formula over keys; raises KeyError if an atom is
        out of range (the rule instance does not exist)."""
        op = f[0]
        if op == 'atom':
            k = self.key(f[1], t + f[3], n)
            if k is None:
                raise KeyError(f)
            if f[2] not in self.consts[f[1]][1]:
                raise ValueError(f'value {f[2]} not in domain of {f[1]}')
            return ('a', k, f[2])
        if op == 'cmp':
            def term(x):
                if x[0] == 'v':
                    return ('v', x[1])
                tt = t + x[2] if x[0] == 'c' else self.stamp(x[2], n)
                k = self.key(x[1], tt, n)
                if k is None:
                    raise KeyError(f)
                return ('k', k)
            return ('cmp', f[1], term(f[2]), term(f[3]))
        if op == 'at':
            return self.ground(f[2], self.stamp(f[1], n), n)
        if op == 'not':
            return ('not', self.ground(f[1], t, n))
        if op in ('and', 'or'):
            return (op, [self.ground(g, t, n) for g in f[1]])
        if op in ('imp', 'iff'):
            return (op, self.ground(f[1], t, n), self.ground(f[2], t, n))
        if op in ('true', 'false'):
            return f
        raise ValueError(f)

    @staticmethod
    def gkeys(g, acc):
        op = g[0]
        if op == 'a':
            acc.add(g[1])
        elif op == 'cmp':
            for x in g[2:]:
                if x[0] == 'k':
                    acc.add(x[1])
        elif op == 'not':
            Domain.gkeys(g[1], acc)
        elif op in ('and', 'or'):
            for h in g[1]:
                Domain.gkeys(h, acc)
        elif op in ('imp', 'iff'):
            Domain.gkeys(g[1], acc)
            Domain.gkeys(g[2], acc)
        return acc

    @staticmethod
    def ev(g, I):
        op = g[0]
        if op == 'a':
            return I[g[1]] == g[2]
        if op == 'cmp':
            def val(x):
                return I[x[1]] if x[0] == 'k' else x[1]
            a, b = val(g[2]), val(g[3])
            o = g[1]
            if o == '=':
                return a == b
            if o == '!=':
                return a != b
            if a == 'none' or b == 'none':
                return False
            a, b = int(a), int(b)
            return {'<': a < b, '>': a > b, '<=': a <= b, '>=': a >= b}[o]
        if op == 'not':
            return not Domain.ev(g[1], I)
        if op == 'and':
            return all(Domain.ev(h, I) for h in g[1])
        if op == 'or':
            return any(Domain.ev(h, I) for h in g[1])
        if op == 'imp':
            return (not Domain.ev(g[1], I)) or Domain.ev(g[2], I)
        if op == 'iff':
            return Domain.ev(g[1], I) == Domain.ev(g[2], I)
        if op == 'true':
            return True
        if op == 'false':
            return False
        raise ValueError(g)

    @staticmethod
    def compile(g):
        """ground formula -> function I -> bool (same meaning as ev)"""
        op = g[0]
        if op == 'a':
            k, v = g[1], g[2]
            return lambda I: I[k] == v
        if op == 'cmp':
            return lambda I, g=g: Domain.ev(g, I)
        if op == 'not':
            f = Domain.compile(g[1])
            return lambda I: not f(I)
        if op == 'and':
            fs = [Domain.compile(h) for h in g[1]]
            return lambda I: all(f(I) for f in fs)
        if op == 'or':
            fs = [Domain.compile(h) for h in g[1]]
            return lambda I: any(f(I) for f in fs)
        if op == 'imp':
            a, b = Domain.compile(g[1]), Domain.compile(g[2])
            return lambda I: (not a(I)) or b(I)
        if op == 'iff':
            a, b = Domain.compile(g[1]), Domain.compile(g[2])
            return lambda I: a(I) == b(I)
        if op == 'true':
            return lambda I: True
        if op == 'false':
            return lambda I: False
        raise ValueError(g)

    def ground_rules(self, n):
        """List of (head_key or None, head_value, ground_body)."""
        rules = []
        for c in self.order:
            if self.kind(c) in ('simple', 'inertial'):
                for v in self.consts[c][1]:
                    rules.append(((c, 0), v, ('a', (c, 0), v)))
        for law in self.laws:
            if law[0] == 'static':
                _, head, G = law
                ts = range(n + 1)
                for t in ts:
                    try:
                        hk = self.key(head[0], t, n) if head else None
                        if head and hk is None:
                            continue
                        g = self.ground(G, t, n)
                    except KeyError:
                        continue
                    rules.append((hk, head[1] if head else None, g))
            else:
                _, head, G, H = law
                for t in range(n):
                    try:
                        hk = self.key(head[0], t + 1, n) if head else None
                        if head and hk is None:
                            continue
                        g = ('and', [self.ground(G, t + 1, n), self.ground(H, t, n)])
                    except KeyError:
                        continue
                    rules.append((hk, head[1] if head else None, g))
        return rules

    def models(self, n, query=()):
        """All models of D_n satisfying the query items [(stamp, formula)], as list of dicts.
        (The models of D_n are enumerated once per n and cached; the query filters them.)"""
        cache = self.__dict__.setdefault('_cache', {})
        if n not in cache:
            cache[n] = self._models(n)
        qg = [self.ground(f, self.stamp(stamp, n), n) for stamp, f in query]
        return [I for I in cache[n] if all(self.ev(g, I) for g in qg)]

    def _models(self, n):
        keys = self.keys(n)

        # one DFS level per constant-time key: rigid constants, then state 0, actions 0, state 1, ...
        def coarse(k):
            c, t = k
            if t is None:
                return 0
            return 2 * t + (2 if self.is_action(c) else 1)

        order = sorted(keys, key=lambda k: (coarse(k), keys.index(k)))
        pos = {k: i for i, k in enumerate(order)}

        def layer(k):
            return pos[k]

        nlayers = len(order)
        layers = [[k] for k in order]
        rules = self.ground_rules(n)
        # checks per layer: ('false', body) and ('atom', key, [(v, body)...])
        checks = [[] for _ in range(nlayers + 1)]
        byhead = {k: [] for k in keys}
        for hk, hv, g in rules:
            if hk is None:
                L = max([layer(k) for k in self.gkeys(g, set())] + [0])
                checks[L].append(('false', self.compile(g)))
            else:
                byhead[hk].append((hv, g))
        for k in keys:
            ks = {k}
            for hv, g in byhead[k]:
                self.gkeys(g, ks)
            L = max(layer(x) for x in ks)
            checks[L].append(('atom', k, [(hv, self.compile(g)) for hv, g in byhead[k]]))
        out = []
        I = {}

        def ok(L):
            for ch in checks[L]:
                if ch[0] == 'false':
                    if ch[1](I):
                        return False
                else:
                    k = ch[1]
                    heads = {hv for hv, g in ch[2] if g(I)}
                    if heads != {I[k]}:
                        return False
            return True

        def rec(L):
            if L == nlayers:
                out.append(dict(I))
                return
            ks = layers[L]
            for vals in itertools.product(*[self.consts[k[0]][1] for k in ks]):
                for k, v in zip(ks, vals):
                    I[k] = v
                if ok(L):
                    rec(L + 1)
            for k in ks:
                I.pop(k, None)

        rec(0)
        return out


def canon(model):
    return tuple(sorted((c, -1 if t is None else t, v) for (c, t), v in model.items()))
