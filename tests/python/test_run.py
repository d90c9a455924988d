# mvdc.run: the runner's closed loop from Python; traces and summaries equal to the CLI's files,
# nothing written without `out`, bad input as ConfigError before anything runs.
import csv
import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import mvdc

SWEEP = "graphs/paper/damping_sweep.yaml"
SHORT = {"duration": 0.4}


def read_trace(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array([[float(v) for v in row] for row in rows[1:]])
    return header, {name: values[:, i] for i, name in enumerate(header)}


def test_trace_and_summary_equal_the_cli_files(cli, tmp_path):
    out = tmp_path / "cli"
    done = cli("run", SWEEP, "--set", "duration=0.4", "--case", "zeta_1", "--case", "zeta_3", "--out", out, "--no-plot")
    assert done.returncode == 0, done.stderr
    results = mvdc.run(SWEEP, cases=["zeta_1", "zeta_3"], set=SHORT)
    assert list(results) == ["zeta_1", "zeta_3"]
    for name, result in results.items():
        header, trace = read_trace(out / name / "trace.csv")
        assert result.columns == header
        assert list(result.trace) == header
        assert result.steps == 400
        for column in header:
            # trace.csv prints the shortest text that reads back to the same double: equal bit for bit
            assert np.array_equal(result.trace[column], trace[column], equal_nan=True), column
        assert result.summary == json.loads((out / name / "summary.json").read_text())
    # the run is a real one: zeta = 1 rings more than zeta = 3 (paper Fig. 3)
    assert results["zeta_1"].summary["peak_force"] > results["zeta_3"].summary["peak_force"]
    assert results["zeta_3"].trace["t"][1] == 0.001


def test_nothing_is_written_without_out(tmp_path, monkeypatch):
    scenario = pathlib.Path(SWEEP).resolve()
    monkeypatch.chdir(tmp_path)
    result = mvdc.run(scenario, cases="zeta_2", set=SHORT)
    assert os.listdir(tmp_path) == []
    assert result["zeta_2"].steps == 400


def test_out_writes_what_the_cli_writes(cli, tmp_path):
    done = cli("run", SWEEP, "--set", "duration=0.2", "--case", "zeta_4", "--out", tmp_path / "cli", "--no-plot")
    assert done.returncode == 0, done.stderr
    mvdc.run(SWEEP, cases=["zeta_4"], set={"duration": 0.2}, out=tmp_path / "py", plot=False)
    listing = lambda root: sorted(str(p.relative_to(root)) for p in root.rglob("*"))
    assert listing(tmp_path / "py") == listing(tmp_path / "cli")
    for f in ["effective.yaml", "summary.csv", "zeta_4/trace.csv", "zeta_4/summary.json", "zeta_4/effective.yaml"]:
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f


def test_bad_input_raises_before_anything_is_written(cli, tmp_path):
    out = tmp_path / "out"
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.run(SWEEP, set={"duration": -1, "sensors.force.dead_tim": 0.01}, out=out)
    printed = cli("run", SWEEP, "--set", "duration=-1", "--set", "sensors.force.dead_tim=0.01", "--out", out)
    assert printed.returncode == 2
    assert str(info.value) + "\n" == printed.stderr
    assert not out.exists()
    assert info.value.file == "--set duration=-1" and (info.value.line, info.value.column) == (1, 10)


def test_unknown_case_and_bad_scenario_position(cli, tmp_path):
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.run(SWEEP, cases="zeta_9")
    printed = cli("run", SWEEP, "--case", "zeta_9", "--out", tmp_path)
    assert str(info.value) + "\n" == printed.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text(pathlib.Path(SWEEP).read_text().replace("duration: 3.0", "duration: fast")
                   .replace("controller: ../mvdfc.yaml", f"controller: {pathlib.Path('graphs/mvdfc.yaml').resolve()}"))
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.run(bad)
    assert info.value.file == str(bad)
    assert info.value.line == 6 and info.value.column == 11
    assert str(info.value) == f"{bad}:6:11: error: duration: expected a number, found 'fast'"


def test_done_when_command_prints_the_summary(tmp_path):
    """The issue's acceptance command, with the full 3 s damping sweep."""
    env = dict(os.environ)
    command = "import mvdc; print(mvdc.run('graphs/paper/damping_sweep.yaml')['zeta_3'].summary)"
    done = subprocess.run([sys.executable, "-c", command], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    summary = eval(done.stdout, {"nan": float("nan")})
    assert set(summary) >= {"peak_force", "settling_time", "steady_state_error"}
    assert abs(summary["steady_state_error"]) < 0.1  # N: settles on the 10 N target


def test_ctrl_c_stops_a_long_run_soon_and_keeps_only_finished_cases(tmp_path):
    """A simulated SIGINT 0.3 s into a run that takes seconds: KeyboardInterrupt within well under
    a second, no summary.csv (as `mvdc run` on SIGINT: finished cases are kept whole)."""
    import _thread
    import threading
    import time

    out = tmp_path / "out"
    timer = threading.Timer(0.3, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        mvdc.run(SWEEP, set={"duration": 120, "outputs": {"plot": False}}, out=out)
    elapsed = time.perf_counter() - t0
    timer.join()
    assert elapsed < 2.0, elapsed  # the whole run: 4 cases x 120 s simulated, about 12 s here
    assert not (out / "summary.csv").exists()
    for case in out.iterdir():
        if case.is_dir():  # a case directory holds a whole case or nothing
            assert sorted(p.name for p in case.iterdir()) in ([], ["effective.yaml", "summary.json", "trace.csv"])


def test_ctrl_c_stops_a_sweep(tmp_path):
    import _thread
    import threading
    import time

    timer = threading.Timer(0.3, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        mvdc.sweep(SWEEP, params={"duration": [300, 301]}, cases="zeta_3", jobs=2, out=tmp_path)
    timer.join()
    assert time.perf_counter() - t0 < 2.0
    assert not (tmp_path / "summary.csv").exists()
    # no run of 300 s simulated finishes in 0.3 s: the partial table is the header alone
    assert (tmp_path / "summary.partial.csv").read_text() == "run,case,duration\n"
