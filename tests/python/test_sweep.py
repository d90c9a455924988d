# mvdc.sweep: the rows of `mvdc sweep`'s summary.csv, computed with the GIL released.
import csv
import math
import threading
import time

import pytest

import mvdc

SWEEP = "graphs/paper/damping_sweep.yaml"
PATH = "controller.nodes.admittance.damping_ratio"


def test_rows_equal_the_cli_summary(cli, tmp_path):
    done = cli("sweep", SWEEP, "--param", f"{PATH}=1.5,2.5", "--param", "duration=0.2,0.3", "--case", "zeta_3",
               "--jobs", "2", "--out", tmp_path)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "summary.csv", newline="") as f:
        expected = list(csv.DictReader(f))
    rows = mvdc.sweep(SWEEP, params={PATH: [1.5, 2.5], "duration": [0.2, 0.3]}, cases="zeta_3", jobs=2)
    assert len(rows) == len(expected) == 4
    assert [(r[PATH], r["duration"]) for r in rows] == [(1.5, 0.2), (1.5, 0.3), (2.5, 0.2), (2.5, 0.3)]
    for row, want in zip(rows, expected):
        assert list(row) == list(want)
        assert row["run"] == int(want["run"]) and row["case"] == want["case"]
        for name, text in want.items():
            if name in ("run", "case", PATH, "duration"):
                continue
            # summary.csv writes 9 significant digits ({:.9g}); the row carries the full double
            assert (math.isnan(row[name]) and text == "") or row[name] == pytest.approx(float(text), rel=1e-8), name


def test_out_writes_the_summary_csv(cli, tmp_path):
    mvdc.sweep(SWEEP, params={PATH: [2]}, cases=["zeta_1"], set={"duration": 0.1}, out=tmp_path / "py")
    done = cli("sweep", SWEEP, "--param", f"{PATH}=2", "--case", "zeta_1", "--set", "duration=0.1", "--out", tmp_path / "cli")
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "py" / "summary.csv").read_text() == (tmp_path / "cli" / "summary.csv").read_text()


def test_bad_parameter_path_is_a_config_error(cli, tmp_path):
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.sweep(SWEEP, params={"controller.nodes.admitance.mass": [1, 2]}, cases="zeta_1")
    printed = cli("sweep", SWEEP, "--param", "controller.nodes.admitance.mass=1,2", "--case", "zeta_1", "--out", tmp_path)
    assert printed.returncode == 2
    assert str(info.value) + "\n" == printed.stderr
    with pytest.raises(ValueError) as info:
        mvdc.sweep(SWEEP, params={PATH: [1]}, jobs=0)
    assert str(info.value) == "sweep: jobs must be at least 1, found 0"


def test_gil_is_released_while_a_sweep_runs():
    """A sweep in one thread, a pure-Python counter in another: the counter keeps running during
    the middle half of the sweep (with the GIL held it could not run at all)."""
    window = {}

    def work():
        window["start"] = time.perf_counter()
        window["rows"] = mvdc.sweep(SWEEP, params={PATH: [1 + 0.25 * k for k in range(16)]}, cases="zeta_3", jobs=1)
        window["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    assert len(window["rows"]) == 16
    start, end = window["start"], window["end"]
    duration = end - start
    assert duration > 0.1, "the sweep is too short to judge"
    middle = [t for t in ticks if start + 0.25 * duration < t < end - 0.25 * duration]
    # about one tick per ms while the GIL is free; none at all while it is held
    assert len(middle) > 0.1 * (0.5 * duration) / 0.001, (len(middle), duration)


def test_two_sweeps_progress_at_once(tmp_path):
    """Two threads each running a sweep that writes every run's files as it finishes: at some
    moment both sweeps are part-way through. With the GIL held they could only run one after the
    other (and this loop could not even look while one runs)."""
    runs = 8
    dirs = [tmp_path / "a", tmp_path / "b"]

    def work(out):
        mvdc.sweep(SWEEP, params={PATH: [1 + 0.5 * k for k in range(runs)]}, cases="zeta_2",
                   set={"outputs": {"plot": False}}, jobs=1, out=out, traces=True)

    threads = [threading.Thread(target=work, args=(d,)) for d in dirs]
    for t in threads:
        t.start()
    seen = []
    while any(t.is_alive() for t in threads):
        seen.append(tuple(len(list(d.glob("runs/*/summary.json"))) for d in dirs))
        time.sleep(0.001)
    for t in threads:
        t.join()
    assert [len(list(d.glob("runs/*/summary.json"))) for d in dirs] == [runs, runs]
    assert any(0 < a < runs and 0 < b < runs for a, b in seen), sorted(set(seen))
