"""mvdc.design: a parameter design from a design spec, as ``mvdc design`` (docs/design.md)."""

from __future__ import annotations

import math
import os
from typing import Any, Optional, Sequence, Union

from . import _core

PathLike = Union[str, "os.PathLike[str]"]


def design(spec: PathLike, out: Optional[PathLike] = None, jobs: int = 1, seed: int = 1,
           shard: Optional[Union[str, Sequence[int]]] = None) -> dict[str, Any]:
    """Runs the design ``spec`` describes, as ``mvdc design SPEC --out DIR --jobs N --seed S
    [--shard K/N]``: screen every grid point with the analysis, simulate the survivors at the
    nominal conditions, certify them by Monte Carlo. Returns a dict:

    - ``"candidates"``: one dict per grid point with candidates.csv's columns, in its order:
      ``point``, each parameter, ``stage`` (``"screened_out"``, ``"nominal_failed"``,
      ``"rejected"``, ``"undecided"``, ``"certified"``), the analysis values, the summary
      metrics, ``objective`` (NaN where not measured), ``nominal.<k>`` (True, False, None: not
      judged), ``samples``, ``passed.<k>``, ``rate.<k>``, ``wilson_low.<k>``, ``wilson_high.<k>``
      (None without samples), ``failed_requirement`` (k from 1, or None), ``note``; k numbers the
      requirements from 1. ``pandas.DataFrame(result["candidates"])`` is the table.
    - ``"columns"``: those column names; ``"parameters"``, ``"requirements"`` (their names),
    - ``"chosen"``: ``{"point": i, "values": {parameter: value}, "row": the candidate}`` for the
      certified point with the best nominal objective, or None (no point meets the requirements,
      or a shard),
    - ``"design_yaml"``: design.yaml's text (the scenario with the chosen values, the
      requirements as ``expect:``; "" without a design), ``"report"``: report.md's text,
    - ``"finished"`` (False for a shard), ``"runs"``, ``"analyses"``, ``"core_seconds"``,
      ``"warnings"`` (the spec's located warnings).

    Without ``out`` nothing is written (the texts are in the result). ``shard``
    (``"K/N"`` or ``(K, N)``) runs one slice of the grid into ``out`` (required then) for
    ``mvdc merge``. Raises ConfigError for a bad spec before anything runs; Ctrl-C stops the
    design (KeyboardInterrupt). The GIL is released while it computes.
    """
    if shard is not None and not isinstance(shard, str):
        k, n = shard
        shard = f"{int(k)}/{int(n)}"
    if shard and out is None:
        raise ValueError("design: a shard writes its rows for `mvdc merge`: give out=")
    raw = _core._design(os.fspath(spec), os.fspath(out) if out is not None else "", int(jobs), int(seed),
                        shard or "")
    return _result(raw)


def _value(text: str) -> Any:
    """A parameter's YAML text as Python: an int or float for a number, else the text."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _number(value: float) -> float:
    return value if math.isfinite(value) else math.nan


def _result(raw: dict[str, Any]) -> dict[str, Any]:
    parameters, requirements = list(raw["parameters"]), list(raw["requirements"])
    count = range(1, len(requirements) + 1)
    columns = list(raw["columns"])  # candidates.csv's, from the table writer
    rows = []
    for (point, values, stage, analysis, metrics, objective, nominal, samples, passed, failed,
         note) in raw["candidates"]:
        row: dict[str, Any] = {"point": point}
        row.update(zip(parameters, map(_value, values)))
        row["stage"] = stage
        row.update(zip(raw["analysis_names"], map(_number, analysis)))
        row.update(zip(raw["metric_names"], map(_number, metrics)))
        row["objective"] = _number(objective)
        for k, judged in zip(count, nominal):
            row[f"nominal.{k}"] = None if judged < 0 else judged == 1
        row["samples"] = samples
        for k, (n, low, high) in zip(count, passed):
            some = samples > 0
            row[f"passed.{k}"] = n if some else None
            row[f"rate.{k}"] = n / samples if some else None
            row[f"wilson_low.{k}"] = low if some else None
            row[f"wilson_high.{k}"] = high if some else None
        row["failed_requirement"] = failed + 1 if failed >= 0 else None
        row["note"] = note
        rows.append(row)
    chosen = None
    if raw["chosen"] >= 0:
        row = next(r for r in rows if r["point"] == raw["chosen"])
        chosen = {"point": raw["chosen"], "values": {p: row[p] for p in parameters}, "row": row}
    return {"candidates": rows, "columns": columns, "parameters": parameters, "requirements": requirements,
            "chosen": chosen, "design_yaml": raw["design_yaml"], "report": raw["report"],
            "finished": raw["finished"], "runs": raw["runs"], "analyses": raw["analyses"],
            "core_seconds": raw["core_seconds"], "warnings": list(raw["warnings"])}
