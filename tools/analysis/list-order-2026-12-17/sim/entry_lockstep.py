# Reads cost dumps (cost_dump.py). Prints march slots per 8-lane group (lavapipe: 2x4 pixels of a patch).
import numpy as np, sys
from cost_dump import load, W, H
from inputs import dumps
def groups(e,a):
    # blockPixel order: 16x16 blocks, patches 4x4 row-major in block, pixels row-major in patch; subgroup=8 consecutive
    out=[]
    for by in range(0,H,16):
        for bx in range(0,W,16):
            for py in range(by,by+16,4):
                for px in range(bx,bx+16,4):
                    if py>=H or px>=W: continue
                    P=e[py:py+4,px:px+4].reshape(16,128)
                    L=a[py:py+4,px:px+4,7].reshape(16)
                    out.append((P,L))
    return out
for f in dumps(sys.argv[1:]):
    a,e=load(f)
    listed=a[:,:,7]
    reached=(e>0)
    ev=np.maximum(e-1,0)
    cur=0; entries=0; serial=0; useful=ev.sum()/8; comp=0; comp_sorted=0; comp_entries=0; comp32=0
    lanes_active=0
    for P,L in groups(e,a):
        if L.min()==0: continue
        R=(P>0); E=np.maximum(P-1,0)
        for g in (slice(0,8),slice(8,16)):
            r=R[g]; x=E[g]
            anyr=r.any(0)
            entries+=anyr.sum()
            cur+=x.max(0).sum()
            serial+=x.sum(1).max()
            lanes_active+=r.sum()
        # compaction over the patch: per entry, pairs with evals>0, in ray order, batches of 8
        for k in np.nonzero(R.any(0))[0]:
            col=E[:,k]; pairs=col[col>0]
            if len(pairs)==0: continue
            for s in range(0,len(pairs),8): comp+=pairs[s:s+8].max()
            ps=np.sort(pairs)[::-1]
            for s in range(0,len(ps),8): comp_sorted+=ps[s:s+8].max()
            comp_entries+=(len(pairs)+7)//8
    ngroups=(H*W)/8
    print(f, "unlisted px", (listed==0).sum())
    print(" per group: lockstep evals %.2f  entries marched %.2f  per-lane-serial %.2f  useful %.2f  lanes/entry %.2f"%(cur/ngroups, entries/ngroups, serial/ngroups, useful/ngroups, lanes_active/max(entries,1)))
    print(" compaction over 16 (per group-equiv): ray order %.2f sorted %.2f batches %.2f"%(comp/ngroups, comp_sorted/ngroups, comp_entries/ngroups))
