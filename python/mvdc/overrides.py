"""Python values as the YAML texts of ``--set PATH=VALUE`` and ``--param PATH=v1,v2``."""

from __future__ import annotations

import math
from typing import Any, Iterable, Mapping, Optional, Union

SetArg = Optional[Union[Mapping[str, Any], Iterable[str]]]


def yaml_text(value: Any) -> str:
    """The YAML flow text of a value: 3 -> '3', 0.5 -> '0.5', True -> 'true', [1, 2] -> '[1, 2]';
    a str is taken as YAML text as it stands (as on the command line)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float) or hasattr(value, "dtype"):
        v = float(value)
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(value, str):
        return value
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}: {yaml_text(v)}" for k, v in value.items()) + "}"
    if hasattr(value, "tolist"):  # numpy arrays
        return yaml_text(value.tolist())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(yaml_text(v) for v in value) + "]"
    raise TypeError(f"cannot write a {type(value).__name__} as a YAML value: {value!r}")


def set_arguments(sets: SetArg) -> list[str]:
    """``{path: value}`` (or an iterable of ``"PATH=VALUE"`` strings) -> ``["PATH=VALUE", ...]``."""
    if sets is None:
        return []
    if isinstance(sets, str):
        return [sets]
    if isinstance(sets, Mapping):
        return [f"{path}={yaml_text(value)}" for path, value in sets.items()]
    return [str(s) for s in sets]


def case_list(cases: Optional[Union[str, Iterable[str]]]) -> list[str]:
    """None -> every case; "name" or ["a", "b"] -> those cases."""
    if cases is None:
        return []
    if isinstance(cases, str):
        return [cases]
    return [str(c) for c in cases]
