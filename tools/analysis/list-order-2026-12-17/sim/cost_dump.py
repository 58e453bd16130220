# The cost dumps the simulations read (docs/results/list-order-2026-12-17/README.md, inputs.py):
# 600x600 x 40 uint32 per pixel, PixelCost
# (8 words) then 128 bytes, one per list entry: 0 = its sphere not reached, else 1 + the SDF
# evaluations the ray spent on it.
import numpy as np
W = H = 600

def load(f):
    """The raw words per pixel, and the per-entry bytes as ints, both [H, W, ...]."""
    a = np.fromfile(f, dtype=np.uint32).reshape(H, W, 40)
    e = a[:, :, 8:40].view(np.uint8).reshape(H, W, 128).astype(np.int32)
    return a, e
