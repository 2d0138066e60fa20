"""wobble: motorcycle stability and eigenvalue analysis with Magic-Formula tyres, from Python.

The same analyses as the ``wobble`` command line, over the same Rust library::

    import wobble
    bike = wobble.load("vehicles/light-motorcycle.toml", set={"bodies.rider.mass": 80})
    sweep = bike.sweep(wobble.speeds(7, 21, 0.5))
    df = sweep.to_pandas()            # speed, mode, real, imag, frequency_hz, damping_ratio, branch
    weave = sweep.of("weave")         # NumPy arrays of one mode
    shapes = sweep.shapes             # complex mode shapes, one row per eigenvalue

Units are SI (m, kg, s, rad, N; frequencies in Hz); signs follow ISO 8855 (roll > 0 leans
right, steer > 0 turns the front left, a radius > 0 is a left turn). Every failure raises
:class:`InputError` (bad files, keys, settings: the command line's exit code 2) or
:class:`AnalysisError` (no trim, no steady turn: exit code 1), both :class:`WobbleError`,
with the message the command line prints. Long runs release the GIL.
"""

from __future__ import annotations

import io
import json
import math
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _wobble
from ._wobble import AnalysisError, InputError, WobbleError

__version__: str = _wobble.__version__

__all__ = [
    "AnalysisError",
    "Corner",
    "Eigenvalues",
    "InputError",
    "Simulation",
    "Vehicle",
    "WobbleError",
    "load",
    "speeds",
]

PathLike = Union[str, "os.PathLike[str]"]

#: The columns of ``wobble sweep --csv`` (``turn`` leads them for a sweep about a steady turn).
SWEEP_COLUMNS: Tuple[str, ...] = (
    "speed",
    "mode",
    "real",
    "imag",
    "frequency_hz",
    "damping_ratio",
    "branch",
)


def _toml_value(value: Any) -> str:
    """A Python value as the TOML text of a ``--set`` override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        x = float(value)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise InputError(f"override value {value!r}: expected a number, a string, a bool or a list")


def _overrides(set: Union[None, Mapping[str, Any], Iterable[str]]) -> List[str]:
    """``{"bodies.rider.mass": 90}`` or ``["bodies.rider.mass=90"]`` as ``KEY=VALUE`` texts."""
    if set is None:
        return []
    if isinstance(set, Mapping):
        return [f"{key}={_toml_value(value)}" for key, value in set.items()]
    if isinstance(set, str):
        raise InputError(f"set={set!r}: expected a dict or a list of 'KEY=VALUE' texts")
    return [str(s) for s in set]


def speeds(
    start: Union[str, float], stop: Optional[float] = None, step: Optional[float] = None
) -> np.ndarray:
    """Speeds (m/s) exactly as ``--speeds`` makes them: ``speeds("7:21:0.5")`` or
    ``speeds(7, 21, 0.5)`` (STOP included; each rounded to 1e-9 m/s, so that 7:21:0.1 gives
    7.3, not 7.300000000000001), or a list ``speeds("5,10,20")``."""
    if isinstance(start, str):
        if stop is not None or step is not None:
            raise InputError("speeds: a text 'START:STOP:STEP' alone, or three numbers")
        text = start
    else:
        if stop is None or step is None:
            raise InputError("speeds: three numbers START, STOP, STEP (or one text)")
        text = f"{float(start)!r}:{float(stop)!r}:{float(step)!r}"
    return np.asarray(_wobble.parse_speeds(text), dtype=float)


def load(path: PathLike, set: Union[None, Mapping[str, Any], Iterable[str]] = None) -> "Vehicle":
    """Loads the vehicle file ``path`` (motorcycle or benchmark-bicycle form) with overrides
    ``set`` (``{"path.to.key": value}``, as ``--set path.to.key=value``)."""
    return Vehicle(_wobble.Vehicle(os.fspath(path), _overrides(set)))


def _speed_list(values: Union[float, Iterable[float]]) -> List[float]:
    array = np.atleast_1d(np.asarray(values, dtype=float))
    if array.ndim != 1:
        raise InputError(f"speeds: expected a number or a 1-D sequence, got shape {array.shape}")
    return [float(v) for v in array]


def _list(values: Union[None, float, Iterable[float]]) -> List[float]:
    if values is None:
        return []
    return [float(v) for v in np.atleast_1d(np.asarray(values, dtype=float))]


class Vehicle:
    """A vehicle file loaded with its overrides (see :func:`load`)."""

    def __init__(self, native: "_wobble.Vehicle") -> None:
        self._native = native

    def __repr__(self) -> str:
        return f"<wobble.Vehicle {self.name!r}: {self.kind}, {self.dof} DOF, {os.fspath(self.path)}>"

    @property
    def path(self) -> str:
        """The vehicle file."""
        return os.fspath(self._native.path)

    @property
    def name(self) -> str:
        """Name for titles (the file's ``name``, else its stem)."""
        return self._native.name

    @property
    def kind(self) -> str:
        """``"motorcycle"`` or ``"bicycle"`` (the benchmark form)."""
        return self._native.kind

    @property
    def dof(self) -> int:
        """Degrees of freedom of the model."""
        return self._native.dof

    @property
    def states(self) -> List[str]:
        """Names of the states of the linearization, in order."""
        return self._native.states

    @property
    def effects(self) -> List[str]:
        """The effects the file switches on."""
        return self._native.effects

    @property
    def overrides(self) -> List[str]:
        """The overrides it was loaded with, ``KEY=VALUE``."""
        return self._native.overrides

    @property
    def warnings(self) -> List[str]:
        """What the loader warned about (the command line's ``warning:`` lines)."""
        return self._native.warnings

    def speed_warnings(self, speed: float) -> List[str]:
        """Why a result at ``speed`` (m/s) may be dubious (below the tyre model's low-speed
        threshold, …)."""
        return self._native.speed_warnings(float(speed))

    def with_set(self, set: Union[Mapping[str, Any], Iterable[str]]) -> "Vehicle":
        """The same file with more overrides (after this vehicle's own; a later one wins)."""
        return Vehicle(self._native.with_overrides(_overrides(set)))

    def trim(self, speed: float) -> Dict[str, Any]:
        """The straight-running trim at ``speed`` (m/s): the keys of ``wobble trim --json``
        (``front_fz``, ``rear_fz`` N, ``front_sag`` m, ``pitch_deg``, ``drive_torque`` N m, …)."""
        return json.loads(self._native.trim_json(float(speed)))

    def steady_turn(
        self, speed: float, radius: Optional[float] = None, lean_deg: Optional[float] = None
    ) -> Dict[str, Any]:
        """The steady turn at ``speed`` (m/s) of ``radius`` (m, > 0 left) or ``lean_deg`` (deg,
        > 0 leans into a left turn): the keys of ``wobble trim --radius R --json``."""
        return json.loads(self._native.steady_turn_json(float(speed), radius, lean_deg))

    def loads(
        self, speed: float, radius: Optional[float] = None, lean_deg: Optional[float] = None
    ) -> Dict[str, Any]:
        """The loads of the trim at ``speed`` (m/s) or of the steady turn of ``radius`` /
        ``lean_deg``: ``joints`` (each joint's ``force`` N and ``moment`` N m on its child side,
        ground axes, and in joint axes), ``tyres``, ``shock``, ``head_bearings`` — the ``loads``
        of ``wobble trim --loads --json`` (docs/loads.md)."""
        return json.loads(self._native.loads_json(float(speed), radius, lean_deg))

    def modes(
        self, speed: float, radius: Optional[float] = None, lean_deg: Optional[float] = None
    ) -> "Eigenvalues":
        """The named eigenvalues and mode shapes at ``speed`` (m/s), about straight running or
        the steady turn of ``radius`` / ``lean_deg`` (``wobble modes``)."""
        return Eigenvalues(self._native.modes(float(speed), radius, lean_deg))

    def sweep(
        self,
        speeds: Union[float, Iterable[float]],
        radius: Optional[float] = None,
        lean_deg: Optional[float] = None,
        threads: Optional[int] = None,
    ) -> "Eigenvalues":
        """The eigenvalues at every one of ``speeds`` (m/s), tracked over speed and named, with
        the critical speeds (``wobble sweep``); on ``threads`` workers (default: one per core;
        the result does not depend on it). Speeds that cannot be analysed are in
        :attr:`Eigenvalues.failures`; when none could be, :class:`AnalysisError`."""
        return Eigenvalues(self._native.sweep(_speed_list(speeds), radius, lean_deg, threads))

    def corner(
        self,
        speeds: Union[float, Iterable[float]],
        radius: Union[None, float, Iterable[float]] = None,
        lean_deg: Union[None, float, Iterable[float]] = None,
    ) -> "Corner":
        """The steady turns of each ``radius`` (m) or ``lean_deg`` (deg) at every one of
        ``speeds`` (``wobble corner``): steer torque, roll, steer, tyre forces …"""
        if radius is not None and lean_deg is not None:
            raise InputError("give radius or lean_deg, not both")
        return Corner(self._native.corner(_speed_list(speeds), _list(radius), _list(lean_deg)))

    def simulate(self, maneuver: str, speed: float, **settings: Any) -> "Simulation":
        """The motorcycle in time (``wobble simulate``): ``maneuver`` ``"straight"``,
        ``"circle"`` or ``"lane-change"`` at ``speed`` (m/s), ridden by the PID + preview rider
        or, with ``no_rider=True``, the free response. ``settings`` are the keys of a simulate
        study's ``[simulate]`` table: ``radius``, ``lead_in``, ``offset``, ``length``,
        ``lane_start`` (m), ``pulse`` ``[torque N m, duration s]``, ``duration`` (s), ``rate``
        and ``cutoff`` (Hz), ``steady_part``, ``loads=True`` (every sample's loads:
        :attr:`Simulation.loads`, :attr:`Simulation.load_peaks`)."""
        asked = {"maneuver": maneuver, "speed": float(speed)}
        for key, value in settings.items():
            asked[key] = [float(v) for v in value] if key == "pulse" else value
        return Simulation(self._native.simulate(json.dumps(asked)))

    def compare(self, measured: PathLike) -> Dict[str, Any]:
        """The model against the measurement file ``measured`` (``wobble compare --json``):
        residuals, ``chi2``, ``n``, per-mode statistics, critical-speed errors, verdicts."""
        return json.loads(self._native.compare_json(os.fspath(measured)))

    def diagnose(
        self,
        measured: PathLike,
        effects: Optional[Sequence[str]] = None,
        steps: int = 0,
        tolerances: Union[None, Mapping[str, str], Iterable[str]] = None,
    ) -> Dict[str, Any]:
        """Which missing effect explains ``measured`` best (``wobble diagnose --json``): every
        candidate of ``effects`` (default: the whole catalog) added and fitted, ranked, then up
        to ``steps`` added one at a time while significant. ``tolerances``: ``{"KEY": "3%"}``
        or ``["KEY=0.01"]`` of the vehicle as built."""
        if isinstance(tolerances, Mapping):
            tolerance_list = [f"{k}={v}" for k, v in tolerances.items()]
        else:
            tolerance_list = [str(t) for t in (tolerances or [])]
        return json.loads(
            self._native.diagnose_json(
                os.fspath(measured), list(effects or []), int(steps), tolerance_list
            )
        )


class Eigenvalues:
    """Eigenvalues at one or more speeds, one row per root (one per conjugate pair, imag >= 0),
    by speed: the rows of ``wobble sweep --csv``. Columns are NumPy arrays."""

    def __init__(self, native: "_wobble.Eigen") -> None:
        self._native = native
        self.speed: np.ndarray = np.asarray(native.speed, dtype=float)
        """Speed (m/s)."""
        self.mode: np.ndarray = np.asarray(native.mode, dtype=object)
        """Mode name (weave, wobble, capsize, …)."""
        self.real: np.ndarray = np.asarray(native.real, dtype=float)
        """Re λ (1/s)."""
        self.imag: np.ndarray = np.asarray(native.imag, dtype=float)
        """Im λ (rad/s), >= 0."""
        self.frequency_hz: np.ndarray = np.asarray(native.frequency_hz, dtype=float)
        """Im λ / 2π (Hz)."""
        self.damping_ratio: np.ndarray = np.asarray(native.damping_ratio, dtype=float)
        """−Re λ / |λ|."""
        self.branch: np.ndarray = np.asarray(native.branch, dtype=np.int64)
        """Index of the tracked root over speed."""
        self.uncertain: np.ndarray = np.asarray(native.uncertain, dtype=bool)
        """True where the name is in doubt (printed ``wobble?``)."""
        self.confidence: np.ndarray = np.asarray(native.confidence, dtype=float)
        """How well the shape fits the name, in [0, 1]."""

    def __len__(self) -> int:
        return len(self.speed)

    def __repr__(self) -> str:
        modes = sorted(set(self.mode))
        return f"<wobble.Eigenvalues: {len(self)} roots at {len(set(self.speed))} speeds; {', '.join(modes)}>"

    @property
    def turn(self) -> Optional[str]:
        """The steady turn in words (``R = 50 m``), ``None`` for straight running."""
        return self._native.turn

    @property
    def eigenvalues(self) -> np.ndarray:
        """λ = real + i·imag (1/s), complex."""
        return self.real + 1j * self.imag

    @property
    def coordinates(self) -> List[str]:
        """Names of the mode-shape coordinates (the columns of :attr:`shapes`): roll, yaw,
        steer, lateral (÷ wheelbase), the lagged slips, pitch, …, then the effects'."""
        return self._native.shape_coordinates

    @property
    def shapes(self) -> np.ndarray:
        """The mode shapes in physical coordinates, complex, one row per eigenvalue (rad, or
        m ÷ wheelbase; zero where the model lacks a coordinate)."""
        return np.asarray(self._native.shape_real, dtype=float) + 1j * np.asarray(
            self._native.shape_imag, dtype=float
        )

    @property
    def failures(self) -> List[Tuple[float, str]]:
        """``(speed, reason)`` of every speed that could not be analysed."""
        return self._native.failures

    @property
    def steady_turn(self) -> Optional[Dict[str, Any]]:
        """For :meth:`Vehicle.modes` in a turn: the steady turn it is about."""
        text = self._native.steady_turn_json
        return None if text is None else json.loads(text)

    @property
    def critical_speeds(self) -> List[Dict[str, Any]]:
        """Where a tracked root's real part crosses zero: ``mode``, ``branch``, ``speed``
        (m/s), ``unstable_above``, ``frequency_hz``, ``refined``."""
        return json.loads(self._native.critical_speeds_json())

    @property
    def branches(self) -> List[str]:
        """The name each tracked branch carries at most of its speeds (index = ``branch``)."""
        return self._native.branches

    def columns(self) -> Dict[str, np.ndarray]:
        """The CSV's columns as arrays (``turn`` first for a sweep about a steady turn)."""
        out: Dict[str, np.ndarray] = {}
        if self.turn is not None:
            out["turn"] = np.asarray([self.turn] * len(self), dtype=object)
        for name in SWEEP_COLUMNS:
            out[name] = getattr(self, name)
        return out

    def of(self, mode: str) -> Dict[str, np.ndarray]:
        """The rows of one mode (``"weave"``), as arrays by column, by speed."""
        pick = self.mode == mode
        return {name: getattr(self, name)[pick] for name in SWEEP_COLUMNS if name != "mode"}

    def to_pandas(self) -> "Any":
        """A pandas DataFrame with exactly the columns of ``wobble sweep --csv``."""
        import pandas as pd

        return pd.DataFrame(self.columns())

    def to_csv(self, path: Optional[PathLike] = None) -> str:
        """The CSV ``wobble sweep --csv`` writes for the same run, byte for byte; written to
        ``path`` if given."""
        return _write(self._native.csv(), path)


class Corner:
    """Steady turns over speed (``wobble corner``), one curve per turn, the curves one after
    the other. Columns are NumPy arrays; :attr:`columns` names them with their units in
    ``wobble corner --help``."""

    def __init__(self, native: "_wobble.Corner") -> None:
        self._native = native
        self.columns: List[str] = native.columns
        self._values = {n: np.asarray(v, dtype=float) for n, v in zip(self.columns, native.values)}
        self.turn: np.ndarray = np.asarray(native.turn, dtype=object)
        """The turn of each row in words (``R = 50 m``, ``lean 30°``)."""

    def __getitem__(self, column: str) -> np.ndarray:
        return self._values[column]

    def __len__(self) -> int:
        return len(self.turn)

    @property
    def stopped(self) -> List[Tuple[str, float, str]]:
        """``(turn, speed, reason)`` of every curve that stopped before the last speed."""
        return self._native.stopped

    def to_pandas(self) -> "Any":
        """A pandas DataFrame with the columns of ``wobble corner --csv``."""
        import pandas as pd

        return pd.DataFrame(self._values)

    def to_csv(self, path: Optional[PathLike] = None) -> str:
        """The CSV ``wobble corner --csv`` writes for the same run, byte for byte."""
        return _write(self._native.csv(), path)


class Simulation:
    """A simulated run (``wobble simulate``): channels as NumPy arrays by name (``time``,
    ``x``, ``y``, ``roll_deg``, ``steer_torque``, …; SI, angles in degrees where the name
    says so)."""

    def __init__(self, native: "_wobble.Simulation") -> None:
        self._native = native
        self.channels: List[str] = native.channels
        self.units: Dict[str, str] = dict(zip(native.channels, native.units))
        self._values = {n: np.asarray(v, dtype=float) for n, v in zip(self.channels, native.values)}

    def __getitem__(self, channel: str) -> np.ndarray:
        return self._values[channel]

    def __len__(self) -> int:
        return len(self._values["time"])

    @property
    def warnings(self) -> List[str]:
        """What to warn about: an unstable rider design, the torque at its limit, an early stop."""
        return self._native.warnings

    @property
    def stopped(self) -> Optional[str]:
        """Why the run ended before its end time, if it did."""
        return self._native.stopped

    @property
    def load_peaks(self) -> List[Dict[str, Any]]:
        """With ``loads=True``: the largest force through each joint and bearing and when
        (``load``, ``label``, ``force`` N, ``time`` s, ``components``)."""
        return json.loads(self._native.load_peaks_json())

    @property
    def loads(self) -> List[Dict[str, Any]]:
        """With ``loads=True``: every sample's loads (as :meth:`Vehicle.loads` gives them)."""
        return json.loads(self._native.loads_json())

    def to_pandas(self) -> "Any":
        """A pandas DataFrame with the columns of ``wobble simulate --out``."""
        import pandas as pd

        return pd.DataFrame(self._values)

    def to_csv(self, path: Optional[PathLike] = None) -> str:
        """The CSV ``wobble simulate --out`` writes for the same run, byte for byte."""
        return _write(self._native.csv(), path)


def _write(text: str, path: Optional[PathLike]) -> str:
    if path is not None:
        with io.open(os.fspath(path), "w", encoding="utf-8", newline="") as f:
            f.write(text)
    return text
