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
