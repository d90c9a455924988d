# mvdc.design: `mvdc design`'s candidates table, chosen point, design.yaml and report.md.
import csv
import math

import pytest

import mvdc

from conftest import SOURCE

SCENARIO = SOURCE / "graphs/paper/delay_sweep.yaml"

# zeta in {1, 2.5, 4} in both layers; the analysed margins at the scenario's 5e4 N/m are 7.56 ms,
# 15.9 ms and 38.8 ms (mvdc analyze): zeta = 1 fails the screen at the nominal 10 ms,
# zeta = 2.5 passes it but not dead times drawn from 5..30 ms, zeta = 4 is certified after 80
# samples without a failure (the Wilson lower bound of 80/80 is 0.954 >= 0.95).
SPEC = f"""\
scenario: {SCENARIO}
case: zeta_3
parameters:
  zeta:
    paths: [controller.nodes.force_control.damping_ratio, controller.nodes.admittance.damping_ratio]
    range: [1, 4]
    levels: 3
conditions:
  dead_time: {{path: sensors.force.dead_time, dist: "uniform(0.005, 0.03, step=0.001)"}}
requirements:
  - {{condition: delay_margin_s > dead_time, probability: 0.95}}
  - {{condition: late_ripple < 0.1, probability: 0.95}}
objective: {{minimize: settling_time}}
certify: {{max_samples: 96, batch: 16}}
compare: {{samples: 16}}
baseline: {{zeta: 2.5}}
"""


@pytest.fixture
def spec(tmp_path):
    path = tmp_path / "spec.yaml"
    path.write_text(SPEC)
    return path


def test_a_small_design_chooses_the_damped_point_and_equals_the_cli(spec, cli, tmp_path):
    result = mvdc.design(spec, out=tmp_path / "py", jobs=2)
    rows = result["candidates"]
    assert len(rows) == 3 and [r["point"] for r in rows] == [0, 1, 2]
    assert [r["zeta"] for r in rows] == [1, 2.5, 4]
    assert [r["stage"] for r in rows] == ["screened_out", "rejected", "certified"]
    assert result["chosen"]["point"] == 2 and result["chosen"]["values"] == {"zeta": 4}
    certified = rows[2]
    assert certified["samples"] == 80
    assert certified["passed.1"] == certified["passed.2"] == 80
    assert certified["wilson_low.1"] == pytest.approx(80 / (80 + 1.959963984540054**2), rel=1e-12)
    assert certified["failed_requirement"] is None and certified["nominal.1"] is True
    assert rows[0]["failed_requirement"] == 1 and rows[0]["samples"] == 0 and rows[0]["rate.1"] is None
    assert math.isnan(rows[0]["objective"])
    assert rows[1]["failed_requirement"] == 1 and rows[1]["wilson_high.1"] < 0.95
    assert result["finished"] and result["runs"] > 0 and result["analyses"] > 0
    assert list(rows[0]) == result["columns"]
    assert "damping_ratio: 4" in result["design_yaml"] and "cases:" not in result["design_yaml"]

    # the same files as the command
    done = cli("design", spec, "--out", tmp_path / "cli", "--jobs", "1")
    assert done.returncode == 0, done.stderr
    for name in ("candidates.csv", "report.md", "design.yaml"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text(), name
    assert result["report"] == (tmp_path / "cli" / "report.md").read_text()
    assert result["design_yaml"] == (tmp_path / "cli" / "design.yaml").read_text()
    with open(tmp_path / "cli" / "candidates.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert list(table[0]) == result["columns"]
    for row, want in zip(rows, table):
        for name, text in want.items():
            value = row[name]
            if value is None or (isinstance(value, float) and math.isnan(value)):
                assert text == "", name
            elif isinstance(value, bool):
                assert text == str(int(value)), name
            elif isinstance(value, (int, float)):
                assert value == pytest.approx(float(text), rel=1e-8), name
            else:
                assert value == text, name


def test_without_out_nothing_is_written_and_the_result_is_the_same(spec, tmp_path, monkeypatch):
    kept = mvdc.design(spec, out=tmp_path / "kept")
    monkeypatch.chdir(tmp_path / "kept")  # not the default out/<spec>_design of the command either
    result = mvdc.design(spec)
    assert sorted(p.name for p in (tmp_path / "kept").iterdir()) == sorted(
        ["candidates.csv", "design.yaml", "pareto.png", "report.md", "shard.yaml"])
    assert result["report"] == kept["report"] and result["design_yaml"] == kept["design_yaml"]
    assert len(result["candidates"]) == len(kept["candidates"]) == 3
    for a, b in zip(result["candidates"], kept["candidates"]):
        assert list(a) == list(b)
        for name in a:
            assert a[name] == b[name] or (a[name] != a[name] and b[name] != b[name]), name  # NaN == NaN


def test_a_shard_writes_its_rows_only(spec, tmp_path):
    first = mvdc.design(spec, out=tmp_path / "s1", shard=(1, 2))
    second = mvdc.design(spec, out=tmp_path / "s2", shard="2/2")
    assert not first["finished"] and first["chosen"] is None
    assert [r["point"] for r in first["candidates"] + second["candidates"]] == [0, 1, 2]
    assert (tmp_path / "s1" / "shard.yaml").exists()
    with pytest.raises(ValueError, match="give out="):
        mvdc.design(spec, shard="1/2")


def test_bad_input(spec, cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(SPEC.replace("levels: 3", "levels: 3\n    scale: cubic"))
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.design(bad)
    printed = cli("design", bad, "--out", tmp_path / "out")
    assert printed.returncode == 2
    assert str(info.value) + "\n" == printed.stderr
    with pytest.raises(ValueError, match="jobs must be at least 1, found 0"):
        mvdc.design(spec, jobs=0)
    with pytest.raises(mvdc.ConfigError):
        mvdc.design(spec, out=tmp_path / "o", shard="3/2")


def test_ctrl_c_stops_a_design(spec, tmp_path):
    import _thread
    import threading
    import time

    slow = tmp_path / "slow.yaml"
    slow.write_text(SPEC.replace("case: zeta_3", "case: zeta_3\nset: {duration: 3000}"))
    timer = threading.Timer(0.3, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        mvdc.design(slow, out=tmp_path / "out", jobs=2)
    timer.join()
    assert time.perf_counter() - t0 < 2.0  # a nominal run of 3000 s simulated takes about 12 s
    assert not (tmp_path / "out" / "report.md").exists()
    # the one point finished before the interrupt (zeta = 1 is screened out by the analysis alone)
    assert (tmp_path / "out" / "candidates.partial.csv").exists()
