"""Queries with their own maxstep (no --maxstep override): `maxstep :: N`, `maxstep :: lo..hi` and
`maxstep :: lo..infinity`, against brute force. usage: python3 check_inline.py"""
import os, sys, json, subprocess
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from domains import DOMAINS
import domains2, domains3, domains4, domains5, domains6, domains7  # noqa
from harness import CAUSEWAY, decode, finish, WORK
from bruteforce import canon
agree = differ = 0
for name, cp, build, queries in DOMAINS:
    dom = build()
    for lab, cpi, pyi, ns in queries:
        bfs = {}
        for n in ns:
            try:
                bfs[n] = {canon(m) for m in dom.models(n, pyi(n) if callable(pyi) else pyi)}
            except KeyError:
                bfs[n] = set()
        hi = max(ns)
        lo = min(ns) + 1 if len(ns) > 1 else min(ns)
        first = next((n for n in ns if n >= lo and bfs[n]), None)
        for spec, want_n in ((str(hi), hi), (f'{lo}..{hi}', first), (f'{lo}..infinity', first)):
            if spec.endswith('infinity') and first is None:
                continue
            path = os.path.join(WORK, f'inline_{name}_{lab}.cp')
            os.makedirs(os.path.dirname(path), exist_ok=True)
            open(path, 'w').write(cp.strip() + f"\n\n:- query label :: {lab}; maxstep :: {spec}{'; ' + cpi if cpi else ''}.\n")
            cmd = [CAUSEWAY, 'solve', path, '--query', lab, '--models', '0', '--format', 'json', '--timeout', '20']
            pr = subprocess.run(cmd, capture_output=True, text=True)
            try:
                js = json.loads(pr.stdout)
            except json.JSONDecodeError:
                differ += 1
                print(f'FAIL {name} q{lab} maxstep :: {spec}: ' + ' '.join(cmd) + '\n   ' + pr.stderr.strip()[:400])
                continue
            want = bfs[want_n] if want_n is not None else set()
            got = {decode(dom, js['maxstep'], m) for m in js['models']} if js['maxstep'] is not None else set()
            if (js['maxstep'] if js['result'] == 'SATISFIABLE' else None) == (want_n if want else None) and got == want:
                agree += 1
            else:
                differ += 1
                print(f'DIFF {name} q{lab} maxstep :: {spec}: brute n={want_n} {len(want)}, causeway {js["result"]} n={js["maxstep"]} {len(got)}')
finish(agree, differ)
