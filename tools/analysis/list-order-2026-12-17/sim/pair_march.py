# Reads cost dumps (cost_dump.py). Prints march slots per 8-lane group (lavapipe: 2x4 pixels of a patch).
import numpy as np, sys
from cost_dump import load, W, H
from inputs import dumps
for f in dumps(sys.argv[1:]):
    a,e=load(f)
    ev=np.maximum(e-1,0)
    # pairs in order (patch, entry, pixel)
    P=ev.reshape(H//4,4,W//4,4,128).transpose(0,2,4,1,3).reshape(-1)
    reached=(e>0).reshape(H//4,4,W//4,4,128).transpose(0,2,4,1,3).reshape(-1)
    pr=P[P>0]
    n=len(pr); pad=(-n)%8
    g=np.concatenate([pr,np.zeros(pad,int)]).reshape(-1,8)
    slots=g.max(1).sum()
    # sorted by evals within chunks of 256 pairs (a workgroup could sort locally)
    print(f,"pairs/px %.3f evals/pair %.2f | pair-march group slots per 8px %.2f  efficiency %.2f"%(n/(H*W), pr.mean(), slots/(H*W/8), pr.sum()/(slots*8)))
    rs=reached.sum()
    print("   sphere-reached pairs/px %.3f"%(rs/(H*W)))
