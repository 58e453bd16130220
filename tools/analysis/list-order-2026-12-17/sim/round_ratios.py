# Per case, the minimum frame B/A of each round of an interleaved_bench.py output folder.
import json,sys,os,statistics
from inputs import run_files
per={}
for r in run_files(sys.argv[1:]):
    side,rnd=os.path.basename(os.path.dirname(r)).split('-')
    for c in json.load(open(r))['cases']:
        per.setdefault(c['id'],{}).setdefault(rnd,{})[side]=min(c['gpu_frame_ms'])
for k,v in per.items():
    ratios=[v[r]['b']/v[r]['a'] for r in sorted(v) if 'a' in v[r] and 'b' in v[r]]
    print('%-58s per-round min B/A: %s  median %.3f'%(k[:58],' '.join('%.2f'%x for x in ratios),statistics.median(ratios)))
