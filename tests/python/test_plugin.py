# mvdc.load_plugin, and graphs that name plugins (as in the CLI).
import numpy as np
import pytest

import mvdc


def test_load_plugin_lists_its_types(example_plugin):
    plugin = mvdc.load_plugin(example_plugin)
    assert plugin.path == str(example_plugin)
    assert plugin.virtual_force_types == ["deadband_external_force"]
    assert plugin.node_types == []


@pytest.mark.parametrize("name, message", [
    ("wrong_abi_plugin", "' was built for plugin ABI version"),
    ("no_abi_plugin", "' has no entry point mvdc_plugin_abi_version (use MVDC_PLUGIN_ABI_EXPORT)"),
    ("no_register_plugin", "' has no entry point mvdc_register_plugin"),
])
def test_broken_plugins_raise_the_cli_message(test_plugin_dir, name, message):
    path = test_plugin_dir / f"{name}.so"
    with pytest.raises(RuntimeError) as info:
        mvdc.load_plugin(path)
    assert str(info.value).startswith(f"plugin '{path}")
    assert message in str(info.value)


def test_missing_plugin():
    with pytest.raises(RuntimeError) as info:
        mvdc.load_plugin("/nonexistent/plugin.so")
    assert str(info.value) == "plugin file '/nonexistent/plugin.so' does not exist"


def example_graph_loading(plugin, directory):
    """The example graph with its plugin entry replaced by `plugin`, written to `directory`."""
    text = open("examples/plugins/deadband_admittance.yaml").read()
    lines = [f"plugins: [{plugin}]" if line.startswith("plugins:") else line for line in text.splitlines()]
    path = directory / "deadband.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.fixture(autouse=True)
def nothing_trusted_by_the_environment(monkeypatch):
    monkeypatch.delenv("MVDC_TRUSTED_DIRS", raising=False)
    monkeypatch.delenv("MVDC_PLUGIN_PATH", raising=False)


def test_a_plugin_path_outside_the_trusted_directories_is_refused(example_plugin, tmp_path):
    path = example_graph_loading(example_plugin, tmp_path)
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph(path)
    assert (info.value.file, info.value.line, info.value.column) == (str(path), 10, 11)
    # the first error (the refused plugin's types are then unknown, the next one)
    assert str(info.value).splitlines()[0] == (
        f"{path}:10:11: error: plugins[0]: plugin '{example_plugin}' is not in a trusted directory; "
        "to load it, trust its directory: "
        f"--trust {example_plugin.parent} or MVDC_TRUSTED_DIRS={example_plugin.parent} "
        "(the graph's own directory: --trust-graph-dir)")


def test_the_graphs_own_directory_when_asked_for(example_plugin, tmp_path):
    (tmp_path / "deadband_external_force.so").write_bytes(example_plugin.read_bytes())
    path = example_graph_loading("deadband_external_force.so", tmp_path)
    with pytest.raises(mvdc.ConfigError):
        mvdc.load_graph(path)
    graph = mvdc.load_graph(path, trust_graph_dir=True)
    assert f"plugin: {tmp_path.resolve() / 'deadband_external_force.so'}\n" in str(graph)


def test_the_shipped_example_by_name_from_the_search_path(example_plugin, monkeypatch):
    monkeypatch.setenv("MVDC_PLUGIN_PATH", str(example_plugin.parent))
    graph = mvdc.load_graph("examples/plugins/deadband_admittance.yaml")
    assert f"plugin: {example_plugin.resolve()}\n" in str(graph)


def test_graph_naming_a_plugin_runs(example_plugin, tmp_path, cli):
    path = example_graph_loading(example_plugin, tmp_path)
    graph = mvdc.load_graph(path, trust=[example_plugin.parent])
    assert str(graph) == cli("graph", path, "--trust", example_plugin.parent).stdout
    assert graph.nodes[1]["virtual_forces"][0]["type"] == "deadband_external_force"
    ctl = mvdc.Controller(graph, 2)
    x = np.array([0.5, -0.505])
    args = (np.zeros(2), np.zeros(2), x, np.zeros(2), np.eye(2))
    ctl.reset(*args)
    for _ in range(200):  # inside the 2 N deadband nothing moves
        ctl.step(*args, np.array([0.0, 1.5]))
    np.testing.assert_array_equal(ctl.motion("admittance")["x"], x)
    for _ in range(3000):  # beyond it the admittance settles where K e = F - width: (3.5 - 2) / 500
        ctl.step(*args, np.array([0.0, 3.5]))
    assert ctl.motion("admittance")["x"][1] - x[1] == pytest.approx(1.5 / 500, rel=1e-3)


def test_bad_plugin_in_a_graph_is_a_config_error(tmp_path, test_plugin_dir):
    path = tmp_path / "g.yaml"
    path.write_text(f"axes: [x]\nplugins: [{test_plugin_dir / 'no_register_plugin.so'}]\nnodes:\n"
                    "  target: {type: target, position: [0]}\n"
                    "  impedance: {type: impedance, reference: target, stiffness: 1}\n")
    with pytest.raises(mvdc.ConfigError) as info:
        mvdc.load_graph(path, trust=[test_plugin_dir])
    assert (info.value.file, info.value.line, info.value.column) == (str(path), 2, 11)
    assert str(info.value).endswith("has no entry point mvdc_register_plugin")
