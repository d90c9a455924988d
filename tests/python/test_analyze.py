# mvdc.analyze: the dict `mvdc analyze --format json` prints.
import json

import pytest

import mvdc

SWEEP = "graphs/paper/damping_sweep.yaml"


def test_equals_the_cli_json(cli):
    printed = cli("analyze", SWEEP, "--format", "json")
    assert printed.returncode == 0, printed.stderr
    assert mvdc.analyze(SWEEP) == json.loads(printed.stdout)


def test_one_case_with_overrides(cli):
    report = mvdc.analyze(SWEEP, case="zeta_3", set={"sensors.force.dead_time": 0.02})
    printed = cli("analyze", SWEEP, "--case", "zeta_3", "--set", "sensors.force.dead_time=0.02", "--format", "json")
    assert report == json.loads(printed.stdout)
    assert [c["case"] for c in report["cases"]] == ["zeta_3"]
    assert report["cases"][0]["dead_time_s"] == pytest.approx(0.02)


def test_bad_case_is_a_config_error(cli):
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.analyze(SWEEP, case="zeta_0")
    printed = cli("analyze", SWEEP, "--case", "zeta_0")
    assert printed.returncode == 2
    assert str(info.value) + "\n" == printed.stderr


STEP_DOWN = "graphs/tasks/step_down.yaml"


def test_at_holds_the_trajectory_where_the_cli_does(cli):
    # waypoint 0 presses the upper face; the last waypoint (the default) is in mid-air past the edge
    first = mvdc.analyze(STEP_DOWN, case="impedance", at="waypoint:0")
    printed = cli("analyze", STEP_DOWN, "--case", "impedance", "--at", "waypoint:0", "--format", "json")
    assert first == json.loads(printed.stdout)
    point = first["cases"][0]["operating_point"]
    assert point["object"] == "upper"
    assert point["tool_position"]["x"] == pytest.approx(0.4, abs=1e-12)
    last = mvdc.analyze(STEP_DOWN, case="impedance")
    assert last == mvdc.analyze(STEP_DOWN, case="impedance", at="last")
    assert last["cases"][0]["operating_point"]["object"] is None  # free space
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.analyze(STEP_DOWN, case="impedance", at="waypoint:2")
    assert "has 2 waypoints" in str(info.value)
