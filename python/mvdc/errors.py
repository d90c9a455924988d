"""mvdc.ConfigError: bad input, reported as ``FILE:LINE:COL: error: KEY.PATH: message``."""

from __future__ import annotations

from typing import NamedTuple, Optional, Sequence


class Diagnostic(NamedTuple):
    """One configuration error: where (1-based line and column, None when unknown), which key path, what."""

    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    path: str
    message: str
    text: str  #: the whole ``file:line:col: error: path: message`` line


class ConfigError(ValueError):
    """Bad input (a graph, a scenario, an override or a sweep parameter).

    ``str(error)`` is the text the ``mvdc`` command prints (one diagnostic per line, every error of
    the file at once); ``file``, ``line`` and ``column`` locate the first one (``line`` and
    ``column`` 1-based, None when unknown) and ``diagnostics`` lists them all.
    """

    def __init__(self, message: str, diagnostics: Sequence[tuple] = ()) -> None:
        super().__init__(message)
        self.diagnostics = [
            Diagnostic(f, line or None, column or None, path, msg, text)
            for (f, line, column, path, msg, text) in diagnostics
        ]
        first = self.diagnostics[0] if self.diagnostics else None
        self.file: Optional[str] = first.file if first else None
        self.line: Optional[int] = first.line if first else None
        self.column: Optional[int] = first.column if first else None
