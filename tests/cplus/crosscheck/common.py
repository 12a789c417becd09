"""Shared helpers for the cross-check scripts.

Each script holds an independent, hand-written ASP encoding of one domain in tests/cplus (plain
atoms, one program per history length n, no C+ translation involved) and the query conditions,
counts the models with the Python clingo package, and compares with the `% expect:` lines of the
.cp file. Models are projected on the shown atoms, which are exactly the domain's constants, so
counts are C+ model counts. Unbounded ranges (`a..infinity`) are searched up to a+10.

usage: python3 tests/cplus/crosscheck/run.py   (or any single script)
"""
import os, re, sys
import clingo

def answer(program, lengths):
    """(result, maxstep, models) for the first length with a model, as `causeway solve` reports."""
    for n in lengths:
        ctl = clingo.Control(["0", "--project=show", f"-c n={n}"], logger=lambda c, m: None)
        ctl.add("base", [], program)
        ctl.ground([("base", [])])
        count = 0
        with ctl.solve(yield_=True) as h:
            for _ in h:
                count += 1
        if count:
            return ("SATISFIABLE", n, count)
    return ("UNSATISFIABLE", None, None)

EXPECT = re.compile(r"^%\s*expect:\s*query\s+(\S+):\s*(SATISFIABLE|UNSATISFIABLE)(?:\s+maxstep\s+(\d+))?(?:\s+models\s+(\d+))?\s*$")

def expectations(cp):
    out = {}
    for line in open(cp):
        m = EXPECT.match(line.strip())
        if m:
            out[m.group(1)] = (m.group(2), m.group(3) and int(m.group(3)), m.group(4) and int(m.group(4)))
    return out

def check(cp_name, domain, queries):
    """queries: {label: (query program, lengths)}. Exits non-zero on any disagreement."""
    cp = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", cp_name)
    want = expectations(cp)
    bad = 0
    for label, (query, lengths) in queries.items():
        got = answer(domain + query, lengths)
        exp = want.get(label)
        # Compare only the fields the expectation states.
        same = exp is not None and got[0] == exp[0] and all(e is None or e == g for e, g in zip(exp[1:], got[1:]))
        bad += not same
        print(f"{'ok  ' if same else 'DIFF'} {cp_name} query {label}: clingo {got}, expected {exp}")
    assert set(queries) == set(want), f"{cp_name}: queries {sorted(want)} expected, {sorted(queries)} cross-checked"
    if bad:
        sys.exit(1)
