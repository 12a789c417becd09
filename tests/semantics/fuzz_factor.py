"""Random small C+ domains whose laws have arithmetic value terms over several constants'
values, to test factoring (src/cplus/factor.rs) and projection (src/cplus/project.rs): every
domain is solved with all models at maxstep 0, 1 and 2 under --encoding standard (which
factors and projects) and --encoding unprojected (which does neither), and the two sets of
models must be equal. No brute-force evaluator: the unprojected translation is the oracle.

Laws: `caused c = T if F after G where W`, `A causes c = T if F`, `default c = T`,
constraints over sums of three values, with nested subterms (((X+Y)*2), (X-(Y+Z))), a subterm
repeated in the head and a `where`, `//` and `mod` (divisors kept nonzero or guarded), abs,
negative sorts, rigid constants, attributes and valued actions, variables named as prefixes of
one another (V, V1, V10), constants inside value terms (dereferenced by the translator).

usage: python3 tests/semantics/fuzz_factor.py [-v] [--seeds N] [--seed0 S] [--keep DIR]
(default 200 seeds from 0; 5 to 15 minutes on one core, mostly in domains with many models).
A domain that differs, or that a side could not answer (an error, a 30 s timeout), is kept in
DIR (default a temporary directory) and its path printed; exit code 1 if any differed. Not in
.ci/run (too slow). CAUSEWAY=… picks another binary."""
import json, os, random, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CAUSEWAY = os.environ.get('CAUSEWAY', os.path.join(ROOT, 'target', 'release', 'causeway'))

SORTS = {'s3': (0, 3), 's5': (-2, 2)}
# Variables per sort; prefixes of one another on purpose.
VARS = {'s3': ['V', 'V1', 'V10'], 's5': ['X', 'X1', 'Y']}


class Gen:
    def __init__(self, seed):
        self.r = random.Random(seed)
        r = self.r
        kinds = ['inertialFluent', 'simpleFluent', 'sdFluent']
        self.fluents = {}  # name -> (kind, sort)
        for name in ['a', 'b', 'c', 'd'][:r.choice([3, 4])]:
            self.fluents[name] = (r.choice(kinds), r.choice(list(SORTS)))
        self.rigid = ('k', r.choice(list(SORTS))) if r.random() < 0.5 else None
        self.valued = ('mv', r.choice(list(SORTS))) if r.random() < 0.6 else None
        self.attr = r.random() < 0.5
        self.actions = ['go'] + (['mv'] if self.valued else [])

    # ------------------------------------------------------------- terms
    def term(self, leaves, depth, neg=True):
        """An arithmetic term over the variables `leaves` (a nonempty list); `neg`: with
        unary minus."""
        r = self.r
        if depth <= 0 or r.random() < 0.3:
            if r.random() < 0.15:
                return str(r.choice([0, 1, 2, -1]))
            return r.choice(leaves)
        k = r.choice(['+', '+', '-', '*', '//', 'mod', 'abs'] + (['neg'] if neg else []))
        if k == 'abs':
            return f'abs({self.term(leaves, depth - 1, neg)})'
        if k == 'neg':
            return f'-({self.term(leaves, depth - 1)})'
        a = self.term(leaves, depth - 1, neg)
        if k in ('//', 'mod'):
            # Divisors: a nonzero number, or a term that may be zero (gringo drops the
            # instance; both encodings must agree).
            b = str(r.choice([2, 3, -2])) if r.random() < 0.7 else self.term(leaves, depth - 1, neg)
        else:
            b = self.term(leaves, depth - 1, neg)
        par = r.random() < 0.8
        t = f'{a} {k} {b}' if k != 'mod' else f'{a} mod {b}'
        return f'({t})' if par else t

    # ------------------------------------------------------------- bindings
    def bind(self, consts, used):
        """Atoms `c = Var` for the constants `consts`, each with a fresh or reused variable."""
        r = self.r
        lits, vs = [], []
        for c in consts:
            s = self.sort_of(c)
            free = [v for v in VARS[s] if v not in used]
            if free and r.random() < 0.9:
                v = r.choice(free)
            else:
                v = r.choice(VARS[s])  # the same variable in two atoms
            used.add(v)
            lits.append(f'{c} = {v}')
            vs.append(v)
        return lits, vs

    def actions_valued(self):
        """The action constants with integer values (a valued action, an attribute), and the
        rigid constant."""
        return ([self.valued[0]] if self.valued else []) + (['amt'] if self.attr else []) + \
            ([self.rigid[0]] if self.rigid else [])

    def sort_of(self, c):
        if c in self.fluents:
            return self.fluents[c][1]
        if self.rigid and c == self.rigid[0]:
            return self.rigid[1]
        if self.valued and c == self.valued[0]:
            return self.valued[1]
        if c == 'amt':
            return 's5'
        raise KeyError(c)

    def where(self, vs):
        r = self.r
        if r.random() < 0.5 or len(vs) < 2:
            return None
        op = r.choice(['>', '<', '>=', '=<', '=', '\\='])
        lhs = self.term(vs, 2)
        rhs = r.choice([str(r.randint(-2, 3)), self.term(vs, 1)])
        return f'{lhs} {op} {rhs}'

    def cond_extra(self):
        """A Boolean-ish condition without variables (a value test or a comparison of
        constants)."""
        r = self.r
        c = r.choice(list(self.fluents))
        lo, hi = SORTS[self.sort_of(c)]
        k = r.random()
        if k < 0.4:
            return f'{c} = {r.randint(lo, hi)}'
        if k < 0.6:
            return f'-({c} = {r.randint(lo, hi)})'
        c2 = r.choice(list(self.fluents))
        return f'{c} + {c2} > {r.randint(-1, 3)}'

    def law(self):
        r = self.r
        k = r.choice(['dyn', 'dyn', 'static', 'causes', 'causes', 'constraint', 'constraint_after', 'default', 'derefs',
                      'joined', 'joined', 'joined'])
        fl = list(self.fluents)
        head = r.choice(fl)
        used = set()
        if k in ('dyn', 'static'):
            now, then = r.sample(fl, r.randint(0, 2)), r.sample(fl, r.randint(1, 3) if k == 'dyn' else 0)
            if k == 'static':
                now = r.sample(fl, r.randint(2, 3))
            nl, nv = self.bind(now, used)
            al, av = self.bind(then, used)
            vs = nv + av
            if len(vs) < 2:
                return None
            t = self.term(vs, 3)
            if not any(ch.isupper() for ch in t):
                return None  # a number out of the head's sort is an error
            cond = nl + ([self.cond_extra()] if r.random() < 0.3 else [])
            s = f'caused {head} = {t}'
            if cond:
                s += ' if ' + ' & '.join(cond)
            if al:
                s += ' after ' + ' & '.join(al + ([f'go'] if r.random() < 0.7 else []))
            w = self.where(vs)
            if w is None and r.random() < 0.3:
                w = f'{t} >= {r.randint(-2, 1)}'  # the head's subterm again
            if w:
                s += f' where {w}'
            return s + '.'
        if k == 'causes':
            act = r.choice(self.actions)
            pre = r.sample(fl, r.randint(1, 3))
            pl, pv = self.bind(pre, used)
            extra = []
            if act == 'mv':
                al, av = self.bind(['mv'], used)
                act_s = al[0]
                pv += av
            elif self.attr and r.random() < 0.6:
                al, av = self.bind(['amt'], used)
                extra = al
                pv += av
                act_s = 'go'
            else:
                act_s = 'go'
            if self.rigid and r.random() < 0.4:
                rl, rv = self.bind([self.rigid[0]], used)
                extra += rl
                pv += rv
            if len(pv) < 2:
                return None
            t = self.term(pv, 3)
            if not any(ch.isupper() for ch in t):
                return None
            s = f'{act_s} causes {head} = {t} if ' + ' & '.join(pl + extra)
            w = self.where(pv)
            if w:
                s += f' where {w}'
            return s + '.'
        if k in ('constraint', 'constraint_after'):
            cs = r.sample(fl, min(len(fl), 3))
            cl, cv = self.bind(cs, used)
            t = self.term(cv, 2)
            t2 = f'({cv[0]} + ({cv[1]} + {cv[2]}))' if len(cv) >= 3 and r.random() < 0.5 else t
            # Mostly a condition few states meet, so that some histories remain.
            op = r.choice(['>', '>', '=', '\\='])
            lhs, rhs = (t2, str(r.randint(3, 7) if op != '\\=' else r.randint(-2, 5))) if r.random() < 0.7 \
                else (t2, self.term(cv, 1))
            if k == 'constraint':
                return f'caused false if ' + ' & '.join(cl) + f' where {lhs} {op} {rhs}.'
            return f'caused false after ' + ' & '.join(cl) + f' where {lhs} {op} {rhs}.'
        if k == 'default':
            pre = r.sample(fl, r.randint(2, 3))
            pl, pv = self.bind(pre, used)
            t = self.term(pv, 2)
            if not any(ch.isupper() for ch in t):
                return None
            return f'default {head} = {t} after ' + ' & '.join(pl) + '.'
        if k == 'joined':
            # The shape factoring looks for: a parenthesized subterm S over the values of two
            # or three atoms, joined with another value Z in the head or a comparison.
            others = [c for c in self.actions_valued() if c != head]
            pool = fl + others
            n = r.randint(3, min(4, len(pool)))
            cs = r.sample(pool, n)
            then = [c for c in cs if c in fl and r.random() < 0.5]
            now = [c for c in cs if c not in then and c in fl]
            acts = [c for c in cs if c not in fl]
            tl, tv = self.bind(then, used)
            nl, nv = self.bind(now, used)
            al, av = self.bind(acts, used)
            vs = tv + nv + av
            z, svs = vs[0], vs[1:]
            if len(set(svs)) < 2:
                return None
            v1, v2 = r.sample(sorted(set(svs)), 2)
            sub = f'{v1} {r.choice(["+", "-", "*", "+"])} {v2}'
            if r.random() < 0.5:
                sub = r.choice([f'({sub}) // 2', f'({sub}) mod 3', f'abs({sub})', f'({sub}) * 2',
                                f'{r.choice(svs)} - ({sub})'])
            sub = f'({sub})'
            op = r.choice(['+', '-', '+', '*'])
            t = r.choice([f'{z} {op} {sub}', f'({sub} {op} {z}) mod 4', sub])
            where = r.choice([None, f'{t} >= 0', f'{sub} > {z}', f'{sub} \\= {z}', f'({sub}) mod 2 = 0'])
            if acts and r.random() < 0.3:
                # an action's value: as a dynamic law's `after` condition
                tl += al
                al = []
            if r.random() < 0.25:
                s = 'caused false'
                where = where or f'{sub} = {z}'
            else:
                s = f'caused {head} = {t}'
            conds = nl
            if conds:
                s += ' if ' + ' & '.join(conds)
            after = tl + al
            if after and r.random() < 0.6:
                after.append('go')
            if after:
                s += ' after ' + ' & '.join(after)
            if where:
                s += ' where ' + where
            return s + '.'
        if k == 'derefs':
            # Constants inside the value term: the translator reads them into variables.
            cs = r.sample(fl, r.randint(2, 3))
            # (With unary minus: `-(c)` inside more arithmetic once lost its sort guard,
            # tests/cplus/negated_value.cp.)
            t = self.term(cs, 2)
            if not any(c in t for c in cs):
                return None
            other = r.choice(fl)
            lo, hi = SORTS[self.sort_of(other)]
            return f'caused {head} = {t} if {other} = {r.randint(lo, hi)} after go.'
        return None

    def domain(self):
        r = self.r
        lines = [':- sorts s3; s5.', ':- objects 0..3 :: s3; -2..2 :: s5.',
                 ':- variables ' + '; '.join(f'{", ".join(VARS[s])} :: {s}' for s in SORTS) + '.',
                 ':- constants']
        decl = [f'  {c} :: {k}({s})' for c, (k, s) in self.fluents.items()]
        if self.rigid:
            decl.append(f'  {self.rigid[0]} :: rigid({self.rigid[1]})')
        decl.append('  go :: exogenousAction')
        if self.valued:
            decl.append(f'  mv :: exogenousAction({self.valued[1]}*)')
        if self.attr:
            decl.append('  amt :: attribute(s5) of go')
        lines.append(';\n'.join(decl) + '.')
        if self.rigid:
            lines.append(f'exogenous {self.rigid[0]}.')
        for c, (k, s) in self.fluents.items():
            lo, hi = SORTS[s]
            if k == 'simpleFluent' and r.random() < 0.3:
                lines.append(f'exogenous {c}.')
            elif k != 'inertialFluent':
                lines.append(f'default {c} = {r.randint(lo, hi)}.')
        if self.attr:
            lines.append('exogenous amt.')
        laws = []
        while len(laws) < r.randint(2, 5):
            l = self.law()
            if l:
                laws.append(l)
        lines += laws
        # A query fixing most of the initial state keeps the number of models small.
        init = [f'{c} = {r.randint(*SORTS[s])}' for c, (k, s) in self.fluents.items() if r.random() < 0.5]
        lines.append(':- query label :: 0; maxstep :: 0' + (f'; 0: {" & ".join(init)}' if init else '') + '.')
        return '\n'.join(lines) + '\n'


def gen(seed):
    return Gen(seed).domain()


def compare(path, n):
    """(decided, equivalent, model counts) of standard against unprojected at maxstep n."""
    cmd = [CAUSEWAY, 'compare', path, path, '--encoding-b', 'unprojected', '--maxstep', str(n),
           '--models', '0', '--format', 'json', '--timeout', '30']
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=200)
    try:
        j = json.loads(p.stdout)
    except json.JSONDecodeError:
        return None, (p.stdout + p.stderr).strip()[:300]
    return j, ''


def main():
    args = sys.argv[1:]
    verbose = '-v' in args

    def opt(name, default):
        if name in args:
            i = args.index(name)
            v = args[i + 1]
            del args[i:i + 2]
            return v
        return default
    seeds, seed0 = int(opt('--seeds', 200)), int(opt('--seed0', 0))
    keep = opt('--keep', None) or tempfile.mkdtemp(prefix='causeway-fuzz-factor-')
    os.makedirs(keep, exist_ok=True)
    bad = factored = undecided = sat = 0
    for seed in range(seed0, seed0 + seeds):
        text = gen(seed)
        path = os.path.join(keep, f'factor_{seed}.cp')
        with open(path, 'w') as f:
            f.write(text)
        tr = subprocess.run([CAUSEWAY, 'translate', path], capture_output=True, text=True)
        if "F'" in tr.stdout:
            factored += 1
        differs = False
        for n in (0, 1, 2):
            j, err = compare(path, n)
            if j is None or j['timed_out']:
                print(f'seed {seed} maxstep {n}: no answer: {path}: {err or "timed out"}')
                undecided += 1
                differs = None
                break
            if not (j['decided'] and j['equivalent']):
                differs = True
                a, b = j['a'], j['b']
                print(f'seed {seed} maxstep {n}: standard {a["result"]} {a["model_count"]} unprojected {b["result"]} {b["model_count"]}: {path}')
                break
            if n == 2 and j['a']['result'] == 'SATISFIABLE':
                sat += 1
            if verbose:
                print(f'seed {seed} maxstep {n}: {j["a"]["result"]} {j["a"]["model_count"]}')
        if differs:
            bad += 1
        elif differs is False:
            os.remove(path)  # kept when it differs or went unanswered
    print(f'{seeds} domains ({factored} with a factored rule, {sat} satisfiable at maxstep 2), {bad} differ, '
          f'{undecided} undecided')
    sys.exit(1 if bad else 0)


if __name__ == '__main__':
    main()
