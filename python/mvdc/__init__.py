"""mvdc: force control with multiple virtual dynamics, from Python.

The same graphs, simulations and analyses as the ``mvdc`` command (docs/python.md):

    import mvdc
    graph = mvdc.load_graph("graphs/mvdfc.yaml", set={"nodes.admittance.damping_ratio": 2})
    print(graph)                                   # as `mvdc graph`
    ctl = mvdc.Controller(graph, joints=2)         # the real-time controller
    results = mvdc.run("graphs/paper/damping_sweep.yaml")
    results["zeta_3"].trace["f_ext.z"], results["zeta_3"].summary
    rows = mvdc.sweep("graphs/paper/damping_sweep.yaml", params={"duration": [1, 2]}, jobs=2)
    mvdc.analyze("graphs/paper/damping_sweep.yaml", case="zeta_3")
    mvdc.test("graphs/paper/paper_scenario.yaml")  # as `mvdc test`: the expect: conditions
    mvdc.replay("trace.csv", graph)                # as `mvdc replay`
    mvdc.design("graphs/design/paper_delay.yaml", jobs=2)["chosen"]  # as `mvdc design`

Bad input raises mvdc.ConfigError (a ValueError) with the ``file:line:col: error: ...`` text.
"""

from __future__ import annotations

import os
import sys
from typing import Any, Iterable, Optional, Union

_WRONG_INTERPRETER = ("the mvdc module needs the interpreter it was built for (Debian's /usr/bin/python3 unless "
                      "CMake was given -DPython3_EXECUTABLE; docs/python.md), with numpy; this is {} (Python {}.{}): {}")
try:
    import numpy  # noqa: F401  (the module's arrays)
    from . import _core
except ImportError as e:  # another python3 earlier on PATH: no numpy, or another version
    raise ImportError(_WRONG_INTERPRETER.format(sys.executable, *sys.version_info[:2], e)) from e
from ._core import FAULTS, LIMITS, Controller, Graph, Plugin
from .errors import ConfigError, Diagnostic
from .overrides import SetArg, set_arguments

#: Whether this mvdc has the simulator: False for a build with MVDC_SIMULATOR=OFF, whose module has the
#: graph, controller and hardware-tool parts only, and whose run, sweep, analyze, test, replay and
#: design raise RuntimeError saying so.
SIMULATOR: bool = _core._simulator
if SIMULATOR:
    from .design import design
    from .runs import RunResult, analyze, replay, run, sweep, test
else:
    def _without_simulator(name: str) -> Any:
        def refuse(*args: Any, **kwargs: Any) -> Any:
            raise RuntimeError(f"mvdc.{name} needs the simulator: this mvdc was built without it (MVDC_SIMULATOR=OFF); "
                               "it has load_graph, validate, load_plugin, Controller, identify_tool and check_signs")
        refuse.__name__ = refuse.__qualname__ = name
        return refuse

    analyze = _without_simulator("analyze")
    design = _without_simulator("design")
    replay = _without_simulator("replay")
    run = _without_simulator("run")
    sweep = _without_simulator("sweep")
    test = _without_simulator("test")

__all__ = ["ConfigError", "Controller", "Diagnostic", "FAULTS", "Graph", "LIMITS", "Plugin", "RunResult",
           "SIMULATOR", "analyze", "check_signs", "design", "identify_tool", "load_graph", "load_plugin", "replay", "run", "sweep", "test",
           "validate"]
if not SIMULATOR:
    __all__.remove("RunResult")


def load_graph(path: Union[str, "os.PathLike[str]"], set: SetArg = None, case: Optional[str] = None,
               trust: Optional[Iterable[Union[str, "os.PathLike[str]"]]] = None,
               trust_graph_dir: bool = False) -> Graph:
    """Loads, validates and builds a graph file; ``set`` overrides values first, like ``--set``
    (``{"nodes.admittance.damping_ratio": 2}``). Plugins the graph names under ``plugins:`` are
    loaded as by the CLI: by name from ``MVDC_PLUGIN_PATH`` and the installed plugin directory,
    by path only from a trusted directory: ``trust`` (like ``--trust DIR``), ``MVDC_TRUSTED_DIRS``,
    or with ``trust_graph_dir`` the graph file's own. With ``case``, ``path`` is a scenario file and
    the graph is that case's controller, with the case's overrides (``set`` paths are then the
    scenario's: ``{"controller.nodes.admittance.damping_ratio": 2}``); its plugins follow
    ``MVDC_PLUGIN_PATH`` and ``MVDC_TRUSTED_DIRS``, as ``run`` does, so ``trust`` and
    ``trust_graph_dir`` are refused with ``case``. Raises ConfigError listing every error."""
    if case and (trust is not None or trust_graph_dir):
        raise ValueError("trust= and trust_graph_dir= apply to a graph file; a scenario case's plugins follow "
                         "MVDC_PLUGIN_PATH and MVDC_TRUSTED_DIRS, as run() does")
    dirs = [os.fspath(d) for d in trust] if trust is not None else []
    return _core._load_graph(os.fspath(path), set_arguments(set), case or "", dirs, trust_graph_dir)


def validate(path: Union[str, "os.PathLike[str]"]) -> dict[str, Any]:
    """Checks a graph or scenario file as ``mvdc validate`` does: ``{"kind": "graph", "nodes": 4}`` or
    ``{"kind": "scenario", "cases": ["zeta_1", ...]}``; raises ConfigError listing every error."""
    return _core._validate(os.fspath(path))


def load_plugin(path: Union[str, "os.PathLike[str]"]) -> Plugin:
    """Loads a plugin shared library on its own and lists the types it adds (``.node_types``,
    ``.virtual_force_types``). Raises RuntimeError with the CLI's message for a missing file, a
    missing entry point, an ABI mismatch or a type name that is already taken. Graphs load the
    plugins they name themselves; this checks one before use."""
    return _core._load_plugin(os.fspath(path))


def identify_tool(log: Union[str, "os.PathLike[str]"], graph: Optional[Graph] = None) -> dict[str, Any]:
    """``mvdc identify-tool LOG [--graph G]`` (docs/hardware.md): the tool's ``mass`` (kg),
    ``center_of_mass`` (m, sensor frame) and the sensor ``bias`` (N, N*m, sensor frame) from a log of
    the wrist sensor at >= 3 static orientations, with ``force_residual``, ``moment_residual``,
    ``force_condition``, ``moment_condition``, the ``poses`` found and the CLI's ``report``. ``graph``
    gives the reading's sign, the sensor frame and gravity. Raises ValueError with the CLI's message
    for a bad log (as ``replay`` does) and for too few or too similar poses."""
    return _core._identify_tool(os.fspath(log), graph)


def check_signs(log: Union[str, "os.PathLike[str]"], graph: Graph) -> dict[str, Any]:
    """``mvdc check-signs LOG --graph G`` (docs/hardware.md): a log of pushing the tool by hand
    replayed through ``graph``; ``right`` (every pushed axis right), ``rows``, and per axis its
    ``verdict`` ("right", "wrong_sign", "frame", "no_force", "unclear", "not_pushed"), ``push`` (m),
    ``largest_force`` (N), ``correlation``, ``follows`` (the axis a frame error takes its force
    from) and ``follows_correlation``; ``report`` is what the CLI prints. Raises ValueError with the
    located message for a bad log or one the graph cannot run on."""
    return _core._check_signs(os.fspath(log), graph)
