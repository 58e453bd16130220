# The inputs the scripts here take on their command line, none of them committed: cost dumps from a
# counting build of 08ecb8b that was not kept (cost_dump.py; entry_lockstep.py, own_next_object.py and
# pair_march.py printed docs/results/list-order-2026-12-17/group-slots-simulation.txt from four of
# them), and tools/interleaved_bench.py --out folders (a-1/, b-1/, a-2/, ... each with its
# results.json; frame_minimums.py and round_ratios.py printed the tables in that run's *-ab*.txt).
# Each exits with a message saying what is missing.
import glob, os, sys
from cost_dump import W, H

def dumps(argv):
    """The cost dump paths named on the command line."""
    if not argv:
        sys.exit(f"usage: {os.path.basename(sys.argv[0])} DUMP... (cost dumps of a counting build, "
                 f"{H}x{W}x40 uint32 each; none is committed)")
    for f in argv:
        if not os.path.isfile(f):
            sys.exit(f"{f}: no such cost dump")
        if os.path.getsize(f) != H * W * 40 * 4:
            sys.exit(f"{f}: {os.path.getsize(f)} bytes, not a cost dump ({H * W * 40 * 4} bytes)")
    return argv

def run_files(argv):
    """The */results.json of the tools/interleaved_bench.py --out folder named on the command line, sorted."""
    if len(argv) != 1:
        sys.exit(f"usage: {os.path.basename(sys.argv[0])} DIR (a tools/interleaved_bench.py --out folder; none is committed)")
    files = sorted(glob.glob(os.path.join(argv[0], '*', 'results.json')))
    if not files:
        sys.exit(f"{argv[0]}: no */results.json in it (not a tools/interleaved_bench.py --out folder)")
    return files
