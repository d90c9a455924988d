"""Controller.step called from a Python loop: the paper's MVDFC graph (graphs/mvdfc.yaml) on a
2-joint arm, numpy arrays in, the torque array out. Prints the median over repeats of the time per
call (docs/performance.md); exits 1 when it is above --max-us.

    PYTHONPATH=build/python /usr/bin/python3 tests/python/bench_controller_step.py
"""
import argparse
import statistics
import sys
import time

import numpy as np

import mvdc


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--graph", default="graphs/mvdfc.yaml")
    parser.add_argument("--calls", type=int, default=100000, help="steps per repeat")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--max-us", type=float, default=float("inf"), help="fail above this median, microseconds")
    args = parser.parse_args()

    graph = mvdc.load_graph(args.graph)
    ctl = mvdc.Controller(graph, joints=2)
    q, dq = np.array([0.3, -1.2]), np.zeros(2)
    x, dx = np.array([0.5, -0.5]), np.zeros(2)
    J = np.array([[-0.4, -0.2], [0.3, 0.1]])
    force = np.array([0.0, 10.0])
    step = ctl.step
    per_call = []
    for _ in range(args.repeats):
        ctl.reset(q, dq, x, dx, J)
        t0 = time.perf_counter()
        for _ in range(args.calls):
            step(q, dq, x, dx, J, force)
        per_call.append((time.perf_counter() - t0) / args.calls * 1e6)
    assert ctl.faults == 0 and np.isfinite(ctl.torque).all()
    median = statistics.median(per_call)
    print(f"Controller.step from Python ({args.graph}, 2 joints): median {median:.2f} us/call, "
          f"min {min(per_call):.2f}, max {max(per_call):.2f} over {args.repeats} x {args.calls} calls")
    if median > args.max_us:
        print(f"FAILED: above {args.max_us} us/call", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
