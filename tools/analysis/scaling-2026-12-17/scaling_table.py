# The README's scaling table (Scaling) from hart bench runs, each a results.json or its folder:
#   --best   --suite scaling --configs "bvh=box traversal=ray path=fragment,tiled" (one or more runs)
#   --small  --scenes <walls of 16, 64, 256> --configs "bvh=none traversal=pruned,ray path=fragment,tiled"
#   --n1024  --scenes <wall of 1024> --configs "bvh=none traversal=pruned path=fragment" --frames 1
# Main camera only (the suite's). Times: GPU median ms; where several BEST runs are given, per case
# the lowest of their medians (the quietest run's; machines are shared and their load comes and goes).
# Without arguments it reads the runs committed in docs/results/scaling-2026-12-17/ and prints that
# folder's table.md; paths given on the command line are taken from the current folder.
#   /usr/bin/python3 tools/analysis/scaling-2026-12-17/scaling_table.py > docs/results/scaling-2026-12-17/table.md
import argparse, json, os
from pathlib import Path

RUN = Path(__file__).resolve().parents[3] / 'docs' / 'results' / 'scaling-2026-12-17'

parser = argparse.ArgumentParser()
parser.add_argument('--best', nargs='+', default=[str(RUN / f'best-run{i}.json') for i in (1, 2, 3)])
parser.add_argument('--small', default=str(RUN / 'small-none.json'))
parser.add_argument('--n1024', default=str(RUN / 'n1024-brute.json'))
args = parser.parse_args()

def cases(path):
    return json.load(open(os.path.join(path, 'results.json') if os.path.isdir(path) else path))['cases']

rows = {}  # objects -> (traversal or 'box', path) -> [case, ...]
for folder in args.best:
    for c in cases(folder):
        rows.setdefault(c['objects'], {}).setdefault(('box', c['path']), []).append(c)
for folder in (args.small, args.n1024):
    for c in cases(folder):
        if c['camera'] == 'main':
            rows.setdefault(c['objects'], {}).setdefault((c['traversal'], c['path']), []).append(c)

def ms(runs):
    return min(c['gpu']['median_ms'] for c in runs) if runs else None

def fmt(v):
    return '—' if v is None else f'{v:.1f}'

print('| objects | hit pixels | brute force | its SDF evals/px | ray, no BVH: fragment | tiled | box BVH, ray: fragment | tiled '
      '| brute force ÷ best | tiled ÷ tiled at 64 | nodes/px | SDF evals/px | evals/step | lane efficiency (8) | build ms |')
print('| ' + ' | '.join(['---:'] * 15) + ' |')
t64 = ms(rows[64][('box', 'tiled')])
for n in sorted(rows):
    r = rows[n]
    tiled = r[('box', 'tiled')]
    k = tiled[0]['counters']  # counters do not depend on the run
    brute = ms(r.get(('none', 'fragment')))
    brute_evals = r[('none', 'fragment')][0]['counters']['sdf_evals_per_pixel'] if ('none', 'fragment') in r else None
    best = min(ms(v) for key, v in r.items() if key[0] != 'none')
    build = min(c['bvh_build_ms'] for c in tiled)
    print(f"| {n} | {k['hit_pixels']} | {fmt(brute)} | {'—' if brute_evals is None else f'{brute_evals:.0f}'} | {fmt(ms(r.get(('ray', 'fragment'))))} | {fmt(ms(r.get(('ray', 'tiled'))))} "
          f"| {fmt(ms(r[('box', 'fragment')]))} | {fmt(ms(tiled))} | {'—' if brute is None else f'{brute / best:.0f}×'} "
          f"| {ms(tiled) / t64:.2f} | {k['bvh_nodes_per_pixel']:.2f} | {k['sdf_evals_per_pixel']:.2f} "
          f"| {k['sdf_evals_per_pixel'] / k['steps_per_pixel']:.2f} | {k['simd8_step_efficiency']:.2f} | {build:.1f} |")
