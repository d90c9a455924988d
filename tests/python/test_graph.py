# mvdc.load_graph, mvdc.validate and mvdc.ConfigError: the same graphs and the same messages as the CLI.
import pathlib

import numpy as np
import pytest

import mvdc

BAD_YAML = sorted(p for p in pathlib.Path(__file__).resolve().parents[1].joinpath("bad_yaml").glob("*.yaml")
                  if not p.with_suffix(".known_bug").exists())
# tests that read a scenario; a build without the simulator refuses one (test_a_scenario_without_the_simulator)
needs_simulator = pytest.mark.skipif(not mvdc.SIMULATOR, reason="built with MVDC_SIMULATOR=OFF")


def test_graph_listing_equals_mvdc_graph(cli):
    graph = mvdc.load_graph("graphs/mvdfc.yaml")
    printed = cli("graph", "graphs/mvdfc.yaml")
    assert printed.returncode == 0
    assert str(graph) == printed.stdout
    dot = cli("graph", "--dot", "graphs/mvdfc.yaml")
    assert graph.to_dot() == dot.stdout


def test_graph_structure():
    graph = mvdc.load_graph("graphs/mvdfc.yaml")
    assert graph.axes == ["x", "z"]
    assert graph.control_period == 0.001
    assert graph.node_names == ["target", "force_control", "admittance", "impedance"]
    assert [n["role"] for n in graph.nodes] == ["source", "virtual", "virtual", "command"]
    assert [n["reference"] for n in graph.nodes] == [None, "target", "force_control", "admittance"]
    assert graph.observable_names == ["force_control.force_error_integral.integral.x",
                                      "force_control.force_error_integral.integral.z",
                                      "force_control.force_error_integral.active.x",
                                      "force_control.force_error_integral.active.z",
                                      "force_control.force_error_integral.desired.x",
                                      "force_control.force_error_integral.desired.z"]
    admittance = graph.nodes[2]
    np.testing.assert_array_equal(admittance["params"]["stiffness"], 500 * np.eye(2))
    np.testing.assert_array_equal(admittance["params"]["damping_ratio"], [3, 3])
    assert admittance["virtual_forces"][0]["type"] == "delayed_external_force"
    assert admittance["virtual_forces"][0]["params"]["dead_time"] == 0.0
    target = graph.nodes[0]
    np.testing.assert_array_equal(target["params"]["position"], [0.5, -0.505])


def test_set_overrides_before_validation(cli):
    graph = mvdc.load_graph("graphs/mvdfc.yaml", set={"nodes.admittance.damping_ratio": [2, 4.5],
                                                      "nodes.admittance.integrator": "exact"})
    params = graph.nodes[2]["params"]
    np.testing.assert_array_equal(params["damping_ratio"], [2, 4.5])
    assert params["integrator"] == "exact"
    assert "damping_ratio: [2, 4.5]" in str(graph)


def test_set_creates_a_safety_section_as_the_cli_does(cli):
    # graphs/mvdfc.yaml has no `safety:`: the override creates it, as `mvdc graph --set` does (one
    # loader for both, framework/graph_builder.h), and its value is checked where it lands
    graph = mvdc.load_graph("graphs/mvdfc.yaml", set={"safety.max_force": 80})
    assert str(graph) == cli("graph", "--set", "safety.max_force=80", "graphs/mvdfc.yaml").stdout
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph("graphs/mvdfc.yaml", set={"safety.max_force": -1})
    printed = cli("validate", "--set", "safety.max_force=-1", "graphs/mvdfc.yaml")
    assert printed.returncode == 2
    assert str(info.value) in printed.stderr
    assert str(info.value).startswith("--set safety.max_force=-1:1:")


def test_bad_set_path_is_a_config_error():
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph("graphs/mvdfc.yaml", set={"nodes.admitance.mass": 2})
    # as for `mvdc run --set`: the "file" is the override, the column the offending part of it
    assert info.value.file == "--set nodes.admitance.mass=2"
    assert (info.value.line, info.value.column) == (1, 22)
    assert str(info.value) == "--set nodes.admitance.mass=2:1:22: error: nodes.admitance.mass: no key 'nodes.admitance' to set (did you mean 'admittance'?)"


def test_bad_set_value_reports_the_overrides_position():
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph("graphs/mvdfc.yaml", set={"nodes.admittance.mass": -1})
    assert str(info.value) == "--set nodes.admittance.mass=-1:1:23: error: nodes.admittance.mass: must be positive, found -1"
    assert (info.value.line, info.value.column) == (1, 23)
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("path", BAD_YAML, ids=lambda p: p.stem)
def test_bad_yaml_corpus_raises_the_expected_text(path):
    expected = path.with_suffix(".expected").read_text().rstrip("\n")
    relative = f"tests/bad_yaml/{path.name}"
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph(relative)
    error = info.value
    assert str(error) == expected
    first = expected.splitlines()[0]
    file, line, column = first.split(": error: ")[0].rsplit(":", 2)
    assert (error.file, error.line, error.column) == (file, int(line), int(column))
    assert [d.text for d in error.diagnostics] == expected.splitlines()
    with pytest.raises(mvdc.ConfigError) as again:
        mvdc.validate(relative)
    assert str(again.value) == expected


def test_missing_file():
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph("graphs/no_such_graph.yaml")
    assert info.value.file == "graphs/no_such_graph.yaml"
    assert "graphs/no_such_graph.yaml" in str(info.value)


@needs_simulator
def test_validate_graph_and_scenario(cli):
    assert mvdc.validate("graphs/mvdfc.yaml") == {"kind": "graph", "nodes": 4}
    assert mvdc.validate("graphs/paper/damping_sweep.yaml") == {
        "kind": "scenario", "cases": ["zeta_1", "zeta_2", "zeta_3", "zeta_4"]}
    printed = cli("validate", "graphs/paper/damping_sweep.yaml")
    assert printed.stdout == "graphs/paper/damping_sweep.yaml: ok (scenario, 4 cases, 2 warnings)\n"  # zeta_1, zeta_2: margins


def test_an_interpreter_without_numpy_gets_told_which_one_to_use():
    import subprocess
    import sys
    done = subprocess.run([sys.executable, "-c", "import sys; sys.modules['numpy'] = None; import mvdc"],
                          capture_output=True, text=True)
    assert done.returncode == 1
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: the mvdc module needs the interpreter it was built for (Debian's "
                           "/usr/bin/python3 unless CMake was given -DPython3_EXECUTABLE; docs/python.md), with numpy; "
                           f"this is {sys.executable} (Python {sys.version_info[0]}.{sys.version_info[1]}): ")


def test_graph_inputs_as_mvdc_graph_lists_them():
    graph = mvdc.load_graph("graphs/mvdfc.yaml")
    position = [i for i in graph.inputs if i["name"] == "target.position"]
    assert position == [{"name": "target.position", "size": 2, "unit": "m", "rampable": True,
                         "description": "the target position X0, node axes"}]
    assert "  target.position: 2 values, m, rampable; the target position X0, node axes\n" in str(graph)


@needs_simulator
def test_load_graph_on_a_scenario_is_one_error_or_its_cases_graph():
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph("graphs/paper/damping_sweep.yaml")
    assert str(info.value) == ("graphs/paper/damping_sweep.yaml: error: a scenario, not a controller graph; load_graph "
                               "loads a graph file, or a scenario case's graph with case=NAME: its controller is "
                               "../mvdfc.yaml (relative to the scenario's folder)")
    assert len(info.value.diagnostics) == 1
    # the case's overrides (zeta = 2), then set's (scenario paths)
    graph = mvdc.load_graph("graphs/paper/damping_sweep.yaml", case="zeta_2")
    np.testing.assert_array_equal(graph.nodes[2]["params"]["damping_ratio"], [2, 2])
    graph = mvdc.load_graph("graphs/paper/damping_sweep.yaml", case="zeta_2",
                            set={"controller.nodes.admittance.damping_ratio": 5})
    np.testing.assert_array_equal(graph.nodes[2]["params"]["damping_ratio"], [5, 5])
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph("graphs/mvdfc.yaml", case="zeta_2")
    assert str(info.value) == "graphs/mvdfc.yaml: error: a graph file has no cases (case= is for a scenario file)"
    # a scenario case's plugins follow the environment, as run() does: trust= is refused with case=
    with pytest.raises(ValueError, match=r"^trust= and trust_graph_dir= apply to a graph file; a scenario case's "
                                         r"plugins follow MVDC_PLUGIN_PATH and MVDC_TRUSTED_DIRS, as run\(\) does$"):
        mvdc.load_graph("graphs/paper/damping_sweep.yaml", case="zeta_2", trust=["graphs"])


@pytest.mark.skipif(mvdc.SIMULATOR, reason="the build has the simulator")
def test_a_scenario_without_the_simulator_is_the_clis_one_line(cli):
    scenario = "graphs/paper/damping_sweep.yaml"
    off = ("graphs/paper/damping_sweep.yaml: error: a scenario: this mvdc was built without the simulator "
           "(MVDC_SIMULATOR=OFF); it reads graph files only")
    printed = cli("validate", scenario)
    assert (printed.returncode, printed.stderr) == (2, off + "\n")
    for call in (lambda: mvdc.validate(scenario), lambda: mvdc.load_graph(scenario),
                 lambda: mvdc.load_graph(scenario, case="zeta_2")):
        with pytest.raises(mvdc.ConfigError) as info:
            call()
        assert str(info.value) == off
    assert mvdc.validate("graphs/mvdfc.yaml") == {"kind": "graph", "nodes": 4}
    for name in ("run", "sweep", "analyze", "test", "replay", "design"):
        with pytest.raises(RuntimeError, match=rf"^mvdc\.{name} needs the simulator: this mvdc was built without "
                                               r"it \(MVDC_SIMULATOR=OFF\); it has load_graph, "):
            getattr(mvdc, name)("graphs/paper/damping_sweep.yaml")
    assert not hasattr(mvdc._core, "_run") and "RunResult" not in mvdc.__all__
