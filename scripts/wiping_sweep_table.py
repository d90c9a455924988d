#!/usr/bin/python3
"""The speed x dead-time table of docs/tasks.md ("Contact tasks") from a sweep of graphs/tasks/wiping.yaml.

    mvdc sweep graphs/tasks/wiping.yaml --set duration=22 \
        --param 'controller.nodes.target.waypoints[1].time=21.5,11.5,5.5,3.5,2.5' \
        --param sensors.force.dead_time=0,0.005,0.01,0.015,0.02,0.025,0.03 --jobs 2 --out out/wiping_sweep
    /usr/bin/python3 scripts/wiping_sweep_table.py out/wiping_sweep/summary.csv

The path is 0.2 m from t = 1.5 s, so the waypoint time w gives the speed 0.2 / (w - 1.5) m/s.
Prints, per case, force_max_error_motion (N) for every speed (columns) and dead time (rows);
a cell is bold when the force left the +/-1 N band while moving (or the run was not finite).
"""
import csv
import sys

WAYPOINT = "controller.nodes.target.waypoints[1].time"
DEAD_TIME = "sensors.force.dead_time"
START, LENGTH, BAND = 1.5, 0.2, 1.0  # s, m, N


def main(path):
    rows = list(csv.DictReader(open(path)))
    cases = list(dict.fromkeys(r["case"] for r in rows))
    speeds = sorted({float(r[WAYPOINT]) for r in rows}, reverse=True)
    delays = sorted({float(r[DEAD_TIME]) for r in rows})
    cell = {(r["case"], float(r[WAYPOINT]), float(r[DEAD_TIME])): r for r in rows}
    for case in cases:
        print(f"\n{case}: force_max_error_motion [N] (bold: outside +/-{BAND:g} N)\n")
        print("| T [ms] | " + " | ".join(f"{LENGTH / (w - START):g} m/s" for w in speeds) + " |")
        print("|---" * (len(speeds) + 1) + "|")
        for d in delays:
            out = []
            for w in speeds:
                r = cell[(case, w, d)]
                v = r["force_max_error_motion"]
                bad = r["finite"] != "1" or v == "" or float(v) > BAND
                text = "nan" if v == "" else f"{float(v):.3g}"
                out.append(f"**{text}**" if bad else text)
            print(f"| {1000 * d:g} | " + " | ".join(out) + " |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/wiping_sweep/summary.csv")
