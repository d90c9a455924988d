#!/usr/bin/env python3
"""rt_check_smoke: `mvdc rt-check graphs/mvdfc.yaml --seconds 2` writes a sane rt_check.json and its
plot; bad input exits 2 with a located message and writes nothing. No latency bound is asserted
(the tests run on shared machines without a real-time kernel); the page faults after the warm-up
are (mlockall and the prefault make them 0 when memory can be locked, as root)."""
import json
import os
import subprocess
import sys
import tempfile

mvdc, source = sys.argv[1], sys.argv[2]
graph = os.path.join(source, "graphs", "mvdfc.yaml")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "rt")
    run = subprocess.run([mvdc, "rt-check", graph, "--seconds", "2", "--cyclictest-seconds", "1", "--out", out],
                         capture_output=True, text=True, timeout=120)
    print(run.stdout, run.stderr)
    check(run.returncode == 0, f"exit status {run.returncode}")
    for line in ("wake-up latency:", "step time:", "missed deadlines:", "page faults after warm-up: minor",
                 "context switches: voluntary"):
        check(line in run.stdout, f"printed: {line}")
    with open(os.path.join(out, "rt_check.json")) as f:
        r = json.load(f)
    check(os.path.getsize(os.path.join(out, "rt_check_latency.png")) > 1000, "the histogram PNG")
    for key in ("wakeup_latency_us", "step_time_us"):
        p = r[key]
        keys = ["p50", "p90", "p99", "p99.9", "p99.99", "max"]
        check(all(k in p for k in keys), f"{key}: {keys}")
        values = [p[k] for k in keys]
        check(all(a <= b for a, b in zip(values, values[1:])), f"{key} ascending: {values}")
        check(values[0] > 0, f"{key}.p50 > 0")
        check(p["count"] == 2000, f"{key}.count {p['count']} == 2000 (2 s at 1 kHz after the warm-up)")
    check(r["missed_deadlines"] >= 0 and r["overruns"] <= r["missed_deadlines"], "missed deadlines")
    pf = r["page_faults_after_warmup"]
    check(pf["major"] == 0, f"major page faults after warm-up: {pf['major']}")
    if r["options"]["memory_locked"]:
        check(pf["minor"] == 0, f"minor page faults after warm-up with memory locked: {pf['minor']}")
    cs = r["context_switches"]
    check(cs["voluntary"] >= 0 and cs["involuntary"] >= 0, "context switches")
    check(r["controller"]["faults"] == 0, "controller faults")
    check(abs(r["controller"]["final_wall_force_n"] - 10.0) < 0.5, "the MVDFC presses its 10 N on the wall")
    check(r["machine"]["online_cpus"] >= 1, "machine")
    check(r["options"]["period_s"] == 0.001 and r["options"]["seconds"] == 2, "options")
    check(r["cyclictest"] is None or "ratio_max" in r["cyclictest"] or "error" in r["cyclictest"], "cyclictest")

    bad = [
        (["graphs/none.yaml"], "graphs/none.yaml: error: cannot open file"),
        ([graph, "--seconds", "0"], "mvdc rt-check: error: --seconds: 0 must be in (0, 86400]"),
        ([graph, "--period", "0.0015"],
         "mvdc rt-check: error: --period: 0.0015 s is not a whole multiple of the graph's control_period 0.001 s"),
    ]
    for args, message in bad:
        bad_out = os.path.join(tmp, "bad")
        b = subprocess.run([mvdc, "rt-check", *args, "--out", bad_out], capture_output=True, text=True, timeout=60,
                           cwd=source)
        check(b.returncode == 2, f"{args}: exit status {b.returncode}")
        check(message in b.stderr, f"{args}: message {b.stderr!r}")
        check(not os.path.exists(bad_out), f"{args}: nothing written")

for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
