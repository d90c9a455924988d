# mvdc.sweep's Monte Carlo (sample, seed, dist, criterion), mvdc.test and mvdc.replay against the
# commands they mirror: mvdc sweep --sample/--dist/--criterion, mvdc test, mvdc replay.
import csv
import math

import pytest

import mvdc

from conftest import SOURCE

SWEEP = "graphs/paper/damping_sweep.yaml"
DISTS = {"environment.objects.workpiece.stiffness": "loguniform(1e4,1e5)",
         "sensors.force.dead_time": "choice(0.005,0.02)"}
CRITERION = "finite == 1 and peak_force > 5"


def test_monte_carlo_rows_and_pass_rates_equal_the_cli(cli, tmp_path):
    args = ["--case", "zeta_2", "--case", "zeta_4", "--sample", "3", "--seed", "5", "--set", "duration=0.6",
            "--criterion", CRITERION]
    for path, text in DISTS.items():
        args += ["--dist", f"{path}={text}"]
    done = cli("sweep", SWEEP, *args, "--out", tmp_path / "cli")
    assert done.returncode == 0, done.stderr
    rows = mvdc.sweep(SWEEP, cases=["zeta_2", "zeta_4"], sample=3, seed=5, dist=DISTS, set={"duration": 0.6},
                      criterion=CRITERION, out=tmp_path / "py")
    for name in ("summary.csv", "pass_rate.csv"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text(), name
    with open(tmp_path / "cli" / "summary.csv", newline="") as f:
        expected = list(csv.DictReader(f))
    assert len(rows) == len(expected) == 6
    for row, want in zip(rows, expected):
        assert list(row) == list(want)
        assert row["sample"] == int(want["sample"])
        assert row["sensors.force.dead_time"] in (0.005, 0.02)
        for path in DISTS:
            assert row[path] == float(want[path])
        assert row["pass"] == (want["pass"] == "1")
    # zeta = 2 presses beyond 5 N within 0.6 s in every sample, zeta = 4 (slower) in none
    assert [r["pass"] for r in rows] == [True] * 3 + [False] * 3


def test_a_draw_the_scenario_cannot_take_names_its_dist_and_sample():
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.sweep(SWEEP, cases="zeta_3", sample=2, dist={"sensors.force.dead_time": "uniform(0.005,0.03)"})
    assert str(info.value).startswith("--dist sensors.force.dead_time=uniform(0.005,0.03) sample 0 "
                                      "(sensors.force.dead_time=")
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.sweep(SWEEP, cases="zeta_3", sample=2, dist={"duration": "normal(1,1,min=2,max=1)"})
    assert str(info.value) == ("--dist duration=normal(1,1,min=2,max=1):1:1: error: duration: normal(mu,sigma): "
                               "needs min < max, found min = 2, max = 1")


def test_test_reports_every_expectation_as_mvdc_test(cli, tmp_path):
    results = mvdc.test(SWEEP, cases=["zeta_1", "zeta_3"])
    printed = cli("test", SWEEP, "--case", "zeta_1", "--case", "zeta_3")
    lines = [l for l in printed.stdout.splitlines() if l.startswith(("PASS", "FAIL"))]
    mine = [f"{'PASS' if e['passed'] else 'FAIL'} {e['where']} [{r['case']}] {e['expression']}: {e['measured']}"
            for r in results for e in r["expectations"]]
    assert mine == lines
    assert [r["case"] for r in results] == ["zeta_1", "zeta_3"]
    assert printed.returncode == (0 if all(r["passed"] for r in results) else 1)
    # the paper scenario without its expect: list
    text = (SOURCE / "graphs/paper/paper_scenario.yaml").read_text()
    text = text[:text.index("\nexpect:")].replace("controller: ../mvdfc.yaml", f"controller: {SOURCE}/graphs/mvdfc.yaml")
    (tmp_path / "plain.yaml").write_text(text + "\n")
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.test(tmp_path / "plain.yaml")
    printed = cli("test", tmp_path / "plain.yaml")
    assert printed.returncode == 2
    assert str(info.value) + "\n" == printed.stderr
    assert str(info.value) == (f"{tmp_path / 'plain.yaml'}: error: expect: nothing to test: no selected case has an "
                               "expectation (add an `expect:` list)")


def test_replay_of_a_runs_trace_reproduces_its_torques_as_the_cli(cli, tmp_path):
    mvdc.run(SWEEP, cases="zeta_2", set={"duration": 0.3, "outputs.robot_state": True}, out=tmp_path / "run",
             plot=False)
    trace = tmp_path / "run" / "zeta_2" / "trace.csv"
    graph = mvdc.load_graph(SWEEP, case="zeta_2")
    result = mvdc.replay(trace, graph, out=tmp_path / "py")
    printed = cli("replay", trace, "--graph", SWEEP, "--case", "zeta_2", "--out", tmp_path / "cli")
    assert printed.returncode == 0, printed.stderr
    assert printed.stdout.splitlines()[0] == result["summary"]
    assert result["summary"] == "replay: 300 steps; largest |tau - tau_log| = 0 N*m (joint 1, t = 0.000 s)"
    assert (result["steps"], result["fault_steps"], result["compared"], result["largest_difference"]) == (
        300, 0, "tau", 0.0)
    assert (tmp_path / "py" / "replay.csv").read_text() == (tmp_path / "cli" / "replay.csv").read_text()
    assert result["csv"] == str(tmp_path / "py" / "replay.csv") and result["warnings"] == []
    with pytest.raises(ValueError) as info:
        mvdc.replay("tests/runner/replay_logs/header_only.csv", mvdc.load_graph("graphs/mvdfc.yaml"),
                    out=tmp_path / "bad")
    assert str(info.value) == "tests/runner/replay_logs/header_only.csv:2: error: no rows after the header"
    assert not (tmp_path / "bad").exists()
    assert math.isfinite(result["time"])
