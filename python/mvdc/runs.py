"""mvdc.run, mvdc.sweep and mvdc.analyze: simulations and analyses of scenario files."""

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


def sweep(scenario: PathLike, params: Mapping[str, Sequence[Any]], jobs: int = 1,
          cases: Optional[Union[str, Iterable[str]]] = None, set: SetArg = None,
          out: Optional[PathLike] = None, traces: bool = False) -> list[dict[str, Any]]:
    """Runs the grid ``params`` (``{path: [values]}``, first path slowest) over the scenario's cases on
    ``jobs`` threads, like ``mvdc sweep``, and returns one row per run: ``{"run": i, "case": name,
    path: value, ..., metric: value, ...}`` (the summary.csv columns; a metric that does not apply
    is NaN). With ``out``, summary.csv is written there (and, with ``traces``, every run's files
    under ``out/runs/<run>/``). The GIL is released while the runs compute, so other Python
    threads keep running.
    """
    texts = [(path, [yaml_text(v) for v in values]) for path, values in params.items()]
    originals = [dict(zip(t, values)) for (_, t), values in zip(texts, params.values())]
    raw = _core._sweep(os.fspath(scenario), texts, int(jobs), set_arguments(set), case_list(cases),
                       os.fspath(out) if out is not None else "", traces)
    rows = []
    for index, case, values, metrics in raw:
        row: dict[str, Any] = {"run": index, "case": case}
        for (path, _), lookup, text in zip(texts, originals, values):
            row[path] = lookup[text]
        for name, value in metrics:
            row[name] = value if math.isfinite(value) else math.nan
        rows.append(row)
    return rows


def analyze(scenario: PathLike, case: Optional[Union[str, Iterable[str]]] = None, set: SetArg = None) -> dict[str, Any]:
    """Linearizes the in-contact loop of the scenario's cases (all, or ``case``) and returns the dict
    ``mvdc analyze --format json`` prints: ``{"cases": [{"case": ..., "sampled": {...}, "axes": [...]}, ...]}``
    (docs/analysis.md)."""
    return json.loads(_core._analyze(os.fspath(scenario), case_list(case), set_arguments(set)))
