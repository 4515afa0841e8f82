"""formsim: multi-robot formation control under faults, from Python.

    import formsim
    sim = formsim.load("scenarios/paper/case1.toml", overrides={"estimation.gamma": 3.0})
    sim.run(until=20.0)
    sim.inject({"id": "cut", "kind": "link_dropout", "targets": ["1->2"], "duration": 5.0})
    sim.run()
    print(sim.digest(), sim.summary()["metrics"]["formation_error_m"])

load() and loads() open a scenario as a Simulation that is stepped from Python and
changed live; run() and check() run whole scenarios as ``formsim run`` and ``formsim
check`` do; read_run() reads a run's files back. The scenario format and the outputs are
those of the command line (docs/scenario-reference.md, docs/outputs.md); docs/python.md
describes this package.
"""
from __future__ import annotations

import math
import numbers
import os
from typing import Any, Iterable, List, Mapping, Optional, Sequence, Union

from ._errors import Diagnostic, ScenarioError, ScenarioWarning, SimulationError
from . import _core
from ._core import Simulation
from ._read_run import Run, read_run
from ._results import RunResult

__version__ = _core.__version__

__all__ = [
    "Diagnostic", "Run", "RunResult", "ScenarioError", "ScenarioWarning", "Simulation", "SimulationError",
    "check", "load", "loads", "read_run", "run", "timeseries_columns",
]


def __dir__() -> List[str]:
    # The API only: not the modules and typing names this file imports.
    return sorted(__all__ + ["__version__"])

Path = Union[str, "os.PathLike[str]"]
Overrides = Union[Mapping[str, Any], Iterable[str], None]


def _toml_string(text: str) -> str:
    # A TOML basic string: quotes, backslashes and what is not printable as \u escapes.
    def escaped(c: str) -> str:
        if c.isprintable() and c not in '"\\':
            return c
        return "\\u%04x" % ord(c) if ord(c) < 0x10000 else "\\U%08x" % ord(c)
    return '"%s"' % "".join(escaped(c) for c in text)


def _toml_value(value: Any, key: str) -> str:
    # The text of `--set key=value`: the loader reads it as TOML, so strings are quoted
    # (a string "true" stays a string) and floats keep their exact shortest form.
    kind = getattr(getattr(value, "dtype", None), "kind", None)  # numpy scalars
    if isinstance(value, bool) or kind == "b":
        return "true" if value else "false"
    if isinstance(value, int) or kind in ("i", "u"):
        return str(int(value))
    if isinstance(value, float) or kind == "f":
        value = float(value)
        if math.isnan(value):
            return "nan"
        return repr(value) if math.isfinite(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, str):
        return _toml_string(value)
    if isinstance(value, (list, tuple)):
        return "[%s]" % ", ".join(_toml_value(v, key) for v in value)
    raise TypeError("overrides[%r]: a %s has no TOML form (use a bool, int, float, str or list)"
                    % (key, type(value).__name__))


def _override_strings(overrides: Overrides) -> List[str]:
    """{"estimation.gamma": 3.0} or ["estimation.gamma=3.0"] -> the command line's --set texts."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        return ["%s=%s" % (key, _toml_value(value, key)) for key, value in overrides.items()]
    if isinstance(overrides, str):
        raise TypeError("overrides: a dict {key: value} or a list of 'key=value' strings, not one string")
    return [str(o) for o in overrides]


def load(path: Path, overrides: Overrides = None, *, live_delay_history: float = 0.0) -> Simulation:
    """Loads a scenario file as a Simulation, ready to step from t = 0.

    ``overrides`` changes values as the command line's ``--set`` does, as a dict
    ``{"estimation.gamma": 3.0, "robots.2.role": "leader", "faults.0.at": 10}`` or a list
    of ``"key.path=value"`` strings. ``live_delay_history`` (s) keeps that much more of
    the sent messages, so that a comm_delay injected later of up to that length acts
    exactly as if it had been in the file.

    Raises ScenarioError, whose message has the command line's ``file:line:column:
    error: ...`` lines and whose ``.diagnostics`` lists them, when the file has errors;
    the loader's warnings are issued as ScenarioWarning.
    """
    return _core._open(os.fspath(path), _override_strings(overrides), float(live_delay_history))


def loads(text: str, name: str = "scenario", overrides: Overrides = None, *,
          live_delay_history: float = 0.0) -> Simulation:
    """Loads a scenario from TOML text; ``name`` stands for the file in messages.

    Otherwise as load(): the same overrides, errors and warnings.
    """
    return _core._open_text(text, name, _override_strings(overrides), float(live_delay_history))


def run(path: Path, out: Optional[Path] = None, overrides: Overrides = None) -> RunResult:
    """Runs a scenario file to its end as ``formsim run`` does, writing the same files.

    ``out`` is the folder for summary.json, timeseries.csv and events.jsonl (default,
    as the command line's: runs/<scenario name>); they appear only when the run
    completes. Returns a RunResult (digest, summary, expectations). Raises ScenarioError
    for a bad file, SimulationError when the run stops early (a non-finite state, a full
    disk), KeyboardInterrupt on Ctrl-C (nothing is then left in ``out``).
    """
    raw = _core._run(os.fspath(path), _override_strings(overrides), None if out is None else os.fspath(out))
    return RunResult._from_core(raw)


def _whole(name: str, value: Any, least: int) -> int:
    """``value`` as an int of at least ``least``: 1.5, True or "3" are refused, not rounded."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or int(value) < least:
        raise ValueError(f"{name}: expected a whole number >= {least}, got {value!r}")
    return int(value)


def check(paths: Union[Path, Sequence[Path]], seeds: Optional[Iterable[int]] = None, jobs: Optional[int] = None,
          overrides: Overrides = None) -> List[RunResult]:
    """Runs scenario files for each seed in parallel and judges their [[expect]] entries,
    as ``formsim check`` does.

    ``seeds`` (e.g. ``range(1, 5)``) overrides ``simulation.seed``; without it each file
    runs once with its own seed. ``jobs`` simulations run at once (default: one per
    hardware thread); results do not depend on it. Every file is loaded before anything
    runs, so a bad one raises ScenarioError at once. Returns one RunResult per file and
    seed, in that order; a run that stopped has ``completed`` False and its ``error``.
    No files are written.
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    seed_list = None if seeds is None else [_whole("seeds", s, 0) for s in seeds]
    raw = _core._check([os.fspath(p) for p in paths], seed_list, 0 if jobs is None else _whole("jobs", jobs, 1),
                       _override_strings(overrides))
    return [RunResult._from_core(r) for r in raw]


def timeseries_columns(safety_layer: bool = False) -> List[str]:
    """The columns of timeseries.csv, in file order: the keys of Simulation.state().

    A scenario with ``[control.safety] enabled = true`` has one more, safety_correction,
    last: pass ``safety_layer=True`` for its columns."""
    return [name for name, _ in _core._timeseries_columns(safety_layer)]
