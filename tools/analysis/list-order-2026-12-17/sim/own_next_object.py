# Reads cost dumps (cost_dump.py). Prints march slots per 8-lane group (lavapipe: 2x4 pixels of a patch).
import numpy as np, sys
from cost_dump import load, W, H
from inputs import dumps
for f in dumps(sys.argv[1:]):
    a,e=load(f)
    # group lanes: patch rows 0-1 and 2-3
    ent=0; ordi=0; ordi_steps_distinct=0; ordi2=0
    ngroups=H*W/8
    for py in range(0,H,4):
        for px in range(0,W,4):
            P=e[py:py+4,px:px+4].reshape(16,128)
            for g in (P[:8],P[8:]):
                E=np.maximum(g-1,0)
                ent+=E.max(0).sum()
                # ordinal aligned over entries with evals>0 (box-filtered) 
                seqs=[list(E[l][E[l]>0]) for l in range(8)]
                objs=[list(np.nonzero(E[l]>0)[0]) for l in range(8)]
                J=max(len(s) for s in seqs)
                for j in range(J):
                    cur=[(seqs[l][j],objs[l][j]) for l in range(8) if j<len(seqs[l])]
                    m=max(c[0] for c in cur)
                    ordi+=m
                    for s in range(1,m+1):
                        ordi_steps_distinct+=len(set(o for ev,o in cur if ev>=s))
                # sphere-reached (incl zero) ordinal: iterations count
                seqs2=[list(E[l][g[l]>0]) for l in range(8)]
                J2=max(len(s) for s in seqs2)
                for j in range(J2):
                    ordi2+=max([seqs2[l][j] for l in range(8) if j<len(seqs2[l])]+[0])
    print(f,"entry-aligned slots %.2f | ordinal(box-filtered) slots %.2f distinct-obj-steps %.2f | ordinal(sphere) slots %.2f"%(ent/ngroups,ordi/ngroups,ordi_steps_distinct/ngroups,ordi2/ngroups))
