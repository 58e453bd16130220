# Per case, every frame's minimum and first quartile of an interleaved_bench.py output folder, A and B.
import json,sys,os
from inputs import run_files
data={}
for r in run_files(sys.argv[1:]):
    side=os.path.basename(os.path.dirname(r))[0]
    for c in json.load(open(r))['cases']:
        data.setdefault(c['id'],{}).setdefault(side,[]).extend(c['gpu_frame_ms'])
for k,v in data.items():
    a=sorted(v['a']); b=sorted(v.get('b',[float('nan')]))
    print('%-58s A min %7.2f p25 %7.2f | B min %7.2f p25 %7.2f | B/A min %.3f p25 %.3f'%(k[:58],a[0],a[len(a)//4],b[0],b[len(b)//4],b[0]/a[0],b[len(b)//4]/a[len(a)//4]))
