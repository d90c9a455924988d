"""mvdc.run, mvdc.sweep, mvdc.analyze, mvdc.test and mvdc.replay: simulations, analyses and checks of
scenario files, and a graph driven by a recorded log."""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from .overrides import SetArg, case_list, set_arguments, yaml_text

PathLike = Union[str, "os.PathLike[str]"]


@dataclass
class RunResult:
    """One simulated case.

    trace: the trace.csv columns (``t``, ``ee.z``, ``f_ext.z``, ``admittance.z``, ...) as numpy
    arrays, one value per control step, equal to what ``mvdc run`` writes; summary: the
    summary.json dict (metrics, None where a metric does not apply).
    """

    case: str
    trace: dict[str, np.ndarray]
    summary: dict[str, Any]
    steps: int
    fault_steps: int  #: control steps that reported a fault
    columns: list[str] = field(default_factory=list)  #: trace.csv's column order
    plot_note: str = ""  #: why no plot was drawn (with ``out``), if none was

    def __repr__(self) -> str:
        return f"<mvdc.RunResult {self.case!r}: {self.steps} steps, summary {self.summary}>"


def run(scenario: PathLike, cases: Optional[Union[str, Iterable[str]]] = None, set: SetArg = None,
        out: Optional[PathLike] = None, plot: bool = True) -> dict[str, RunResult]:
    """Simulates a scenario's cases (all, or ``cases``) and returns ``{case: RunResult}`` in file order.

    ``set`` overrides values before validation, like ``mvdc run --set``: ``{"duration": 0.5,
    "controller.nodes.admittance.damping_ratio": 2}``. Nothing is written unless ``out`` names a
    directory; then it holds what ``mvdc run --out DIR`` writes (``plot=False`` skips the PNGs).
    Raises ConfigError for bad input before anything runs or is written. The GIL is released
    while the cases run.
    """
    raw = _core._run(os.fspath(scenario), case_list(cases), set_arguments(set),
                     os.fspath(out) if out is not None else "", plot)
    results: dict[str, RunResult] = {}
    for r in raw:
        data = r["data"]
        trace = {name: data[i] for i, name in enumerate(r["columns"])}
        results[r["case"]] = RunResult(case=r["case"], trace=trace, summary=json.loads(r["summary_json"]),
                                       steps=r["steps"], fault_steps=r["fault_steps"], columns=list(r["columns"]),
                                       plot_note=r["plot_note"])
    return results


def sweep(scenario: PathLike, params: Optional[Mapping[str, Sequence[Any]]] = None, jobs: int = 1,
          cases: Optional[Union[str, Iterable[str]]] = None, set: SetArg = None,
          out: Optional[PathLike] = None, traces: bool = False, sample: int = 0, seed: int = 1,
          dist: Optional[Mapping[str, str]] = None, criterion: Optional[str] = None) -> list[dict[str, Any]]:
    """Runs the grid ``params`` (``{path: [values]}``, first path slowest) over the scenario's cases on
    ``jobs`` threads, like ``mvdc sweep``, and returns one row per run: ``{"run": i, "case": name,
    path: value, ..., metric: value, ...}`` (the summary.csv columns; a metric that does not apply
    is NaN). With ``out``, summary.csv is written there (and, with ``traces``, every run's files
    under ``out/runs/<run>/``). The GIL is released while the runs compute, so other Python
    threads keep running.

    Monte Carlo, as ``mvdc sweep --sample N --seed S --dist PATH=DIST --criterion EXPR``
    (docs/cluster.md): ``sample`` draws per grid point of ``dist`` (``{path: "normal(0.3,0.2,min=0)"}``);
    each row gains ``"sample"`` and every dist path with its drawn value, and with ``criterion`` a
    ``"pass"`` (True/False). With ``out`` and ``criterion``, pass_rate.csv is written too.
    """
    params = params or {}
    texts = [(path, [yaml_text(v) for v in values]) for path, values in params.items()]
    originals = [dict(zip(t, values)) for (_, t), values in zip(texts, params.values())]
    dists = [f"{path}={text}" for path, text in (dist or {}).items()]
    raw = _core._sweep(os.fspath(scenario), texts, int(jobs), set_arguments(set), case_list(cases),
                       os.fspath(out) if out is not None else "", traces, int(sample), int(seed), dists,
                       criterion or "")
    rows = []
    for index, case, values, metrics, sample_index, draws, passed in raw:
        row: dict[str, Any] = {"run": index, "case": case}
        for (path, _), lookup, text in zip(texts, originals, values):
            row[path] = lookup[text]
        if dists:
            row["sample"] = sample_index
            for path, text in zip((dist or {}).keys(), draws):
                row[path] = _drawn_value(text)
        for name, value in metrics:
            row[name] = value if math.isfinite(value) else math.nan
        if criterion:
            row["pass"] = passed == 1
        rows.append(row)
    return rows


def _drawn_value(text: str) -> Any:
    """A drawn value as Python: a float for a number, else the YAML text (a choice of lists)."""
    try:
        return float(text)
    except ValueError:
        return text


def analyze(scenario: PathLike, case: Optional[Union[str, Iterable[str]]] = None, set: SetArg = None,
            at: str = "last") -> dict[str, Any]:
    """Linearizes the in-contact loop of the scenario's cases (all, or ``case``) and returns the dict
    ``mvdc analyze --format json`` prints: ``{"cases": [{"case": ..., "sampled": {...}, "axes": [...]}, ...]}``
    (docs/analysis.md). ``at`` is ``mvdc analyze --at``: where a moving source is held, ``"last"``
    (its last waypoint), ``"waypoint:K"`` (from 0) or ``"time:S"`` (s after the reset)."""
    return json.loads(_core._analyze(os.fspath(scenario), case_list(case), set_arguments(set), at))


def test(scenario: PathLike, cases: Optional[Union[str, Iterable[str]]] = None,
         set: SetArg = None) -> list[dict[str, Any]]:
    """Checks the scenario's ``expect:`` conditions as ``mvdc test`` does (docs/testing.md): runs every
    selected case that has expectations and returns one dict per case, ``{"case": name, "passed":
    bool, "run_error": "" or why the run failed, "expectations": [{"expression": text, "where":
    "FILE:LINE:COL", "passed": bool, "measured": "settling_time = 0.62, bound < 1"}, ...]}``.
    Raises ConfigError for bad input (and when no selected case has an expectation) before anything
    runs. The GIL is released while the cases run."""
    results = _core._test(os.fspath(scenario), case_list(cases), set_arguments(set))
    for r in results:
        r["passed"] = not r["run_error"] and all(e["passed"] for e in r["expectations"])
    return results


def replay(log: PathLike, graph: Any, out: Optional[PathLike] = None) -> dict[str, Any]:
    """Drives ``graph`` (an mvdc.Graph: ``mvdc.load_graph(file)``, or a scenario case's with
    ``case=``) from a recorded log as ``mvdc replay`` does (docs/replay.md) and writes replay.csv to
    ``out`` (default: ``replay/`` beside the log). Returns ``{"steps", "fault_steps", "position",
    "compared" ("tau", "q_cmd" or ""), "largest_difference", "joint", "time", "summary" (the line
    mvdc replay prints), "warnings" (located, e.g. a log recorded in another task frame), "csv"}``.
    A bad log raises ValueError with the CLI's ``LOG:LINE: error: ...`` text, and nothing is written."""
    return _core._replay(os.fspath(log), graph, os.fspath(out) if out is not None else "")
