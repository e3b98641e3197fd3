"""Speed traces (drive cycles): loading, validation and resampling.

A trace is a pandas frame with columns ``t_s`` [s] and ``v_mps`` [m/s] at a uniform 1 s step
(Eq. (3) is identified at 1 s).  Built-in cycles ship in ``data/cycles/`` with their source.

Road grade
----------
A trace may carry the road grade as ``grade_pct`` (rise per distance travelled over step ``k``, [%]) or the
elevation ``z_m`` [m] of every sample (one of the two).  :func:`validate_trace` turns ``z_m`` into
``grade_pct`` of every step, ``100 (z[k+1] - z[k]) / ds_k`` with the step's distance
``ds_k = (v[k] + v[k+1]) / 2 · dt`` (the convention of :mod:`hevptm.formulations.vehicle`; the last
step, which has no next sample, is flat), so that the road load's grade work over the trace is
exactly ``m g (z_end - z_0)``.  :func:`trace_grade_rad` gives the grade the road-load function
takes: ``grade_pct / 100`` (the small-angle form of
:func:`hevptm.formulations.vehicle.road_load_force_n`, ``sin θ ≈ tan θ``).  A trace without either
column is flat (grade 0).

A grade belongs to the road, not to the clock: :func:`grade_along` places a trace's grade on
another speed driven along the same road (elevation interpolated in distance), so a policy that
drives the route at another speed is scored on the same hills.
"""

from __future__ import annotations

import io as _io
import numbers
from importlib import resources
from pathlib import Path

import numpy as np
import pandas as pd

from .params import ParameterError, read_text_file

BUILTIN_CYCLES = ("udds", "hwfet")  # shipped in data/cycles/
SYNTHETIC_CYCLES = {"stopgo": "stopgo", "stop-and-go": "stopgo", "urban": "stopgo"}  # name -> generator
CYCLE_HELP = "udds, hwfet, stopgo (synthetic urban stop-and-go) or a CSV file with columns t_s [s], v_mps [m/s]"
DT_S = 1.0
REQUIRED_COLUMNS = ("t_s", "v_mps")
GRADE_COLUMNS = ("grade_pct", "z_m")  # optional, one of the two
GRADE_MAX_PCT = 30.0  # steepest grade accepted in a trace [%] (public roads stay below ~25-30 %)


class TraceError(ParameterError):
    """A speed trace is malformed."""


def builtin_cycle_path(name: str) -> Path:
    """Path of a built-in cycle CSV."""
    return Path(str(resources.files("hevptm.data").joinpath("cycles", f"{name}.csv")))


def validate_trace(df: pd.DataFrame, where: str = "trace", v_max_mps: float = 40.0) -> pd.DataFrame:
    """Check a speed trace and return it as a clean float frame.

    Columns ``t_s, v_mps``, and ``grade_pct`` when the trace carries ``grade_pct`` or ``z_m`` (see
    the module notes).

    Raises
    ------
    TraceError
        Naming the column/row and the allowed range when columns are missing, values are
        non-finite or negative or above ``v_max_mps``, time steps are not uniform 1 s, both
        ``grade_pct`` and ``z_m`` are given, or a grade lies outside ``±GRADE_MAX_PCT``.
    """
    df = df.rename(columns=lambda c: c.strip() if isinstance(c, str) else c)
    missing = [c for c in REQUIRED_COLUMNS if c not in df.columns]
    if missing:
        found = [str(c) for c in df.columns]
        hint = ""
        if len(found) == 1 and any(sep in found[0] for sep in ";\t|"):
            sep = next(sep for sep in ";\t|" if sep in found[0])
            hint = f" (the file seems to separate columns by {sep!r}; use commas)"
        raise TraceError(f"{where}: missing column(s) {missing}; found columns {found}{hint}; "
                         "a trace needs columns t_s [s], v_mps [m/s]")
    if len(df) < 2:
        raise TraceError(f"{where}: needs at least 2 rows, got {len(df)}")
    out = pd.DataFrame({c: pd.to_numeric(df[c], errors="coerce") for c in ("t_s", "v_mps")})
    for c, unit in (("t_s", "s"), ("v_mps", "m/s")):
        bad = ~np.isfinite(out[c].to_numpy())
        if bad.any():
            i = int(np.argmax(bad))
            raise TraceError(f"{where}: {c} must be finite numbers; row {i} is {_shown(df[c].iloc[i])}")
    v = out["v_mps"].to_numpy()
    if (v < 0).any() or (v > v_max_mps).any():
        i = int(np.argmax((v < 0) | (v > v_max_mps)))
        raise TraceError(f"{where}: v_mps = {v[i]} m/s at row {i} is outside the allowed range [0, {v_max_mps}] m/s")
    dt = np.diff(out["t_s"].to_numpy())
    if not np.allclose(dt, DT_S, atol=1e-6):
        i = int(np.argmax(~np.isclose(dt, DT_S, atol=1e-6)))
        raise TraceError(
            f"{where}: t_s must advance in uniform steps of {DT_S} s (Eq. (3) is identified at 1 s); "
            f"step {i}->{i + 1} is {dt[i]} s. Resample first (hevptm.formulations.cycles.resample_trace)")
    grade = _grade_pct(df, v, where)
    if grade is not None:
        out["grade_pct"] = grade
    return out.reset_index(drop=True)


def step_distance_m(v_mps: np.ndarray) -> np.ndarray:
    """Distance [m] of every 1-s step of a trace at its mean speed, ``(v_k + v_k+1) / 2 · Δt`` (the
    last step at the last speed): the distance the grade of a step is taken over (module notes)."""
    return 0.5 * (v_mps + np.append(v_mps[1:], v_mps[-1])) * DT_S


def _grade_pct(df: pd.DataFrame, v_mps: np.ndarray, where: str) -> np.ndarray | None:
    """The ``grade_pct`` of every step from a ``grade_pct`` or ``z_m`` column (module notes); None if neither."""
    given = [c for c in GRADE_COLUMNS if c in df.columns]
    if not given:
        return None
    if len(given) > 1:
        raise TraceError(f"{where}: give either grade_pct [%] or z_m [m], not both")
    col = given[0]
    x = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(x)
    if bad.any():
        i = int(np.argmax(bad))
        raise TraceError(f"{where}: {col} must be finite numbers; row {i} is {_shown(df[col].iloc[i])}")
    if col == "grade_pct":
        grade = x
    else:
        dz = np.append(np.diff(x), 0.0)
        ds = step_distance_m(v_mps)
        moving = ds > 0.0
        still = ~moving & (dz != 0.0)
        if still.any():
            i = int(np.argmax(still))
            raise TraceError(f"{where}: z_m changes by {dz[i]:g} m from row {i} to {i + 1} while the vehicle "
                             "stands (v_mps = 0); elevation can change only with distance travelled")
        grade = np.where(moving, 100.0 * dz / np.where(moving, ds, 1.0), 0.0)
    off = np.abs(grade) > GRADE_MAX_PCT
    if off.any():
        i = int(np.argmax(off))
        what = "grade_pct" if col == "grade_pct" else f"grade_pct (from z_m, rows {i}-{i + 1})"
        raise TraceError(f"{where}: {what} = {grade[i]:.4g} % at row {i} is outside the allowed range "
                         f"[-{GRADE_MAX_PCT:g}, {GRADE_MAX_PCT:g}] %")
    return grade


def trace_grade_rad(trace: pd.DataFrame):
    """Road grade of every step for :func:`hevptm.formulations.vehicle.road_load_force_n` [rad]:
    ``grade_pct / 100`` of a validated trace (small angle), or ``0.0`` for a flat trace (no column)."""
    if "grade_pct" not in trace.columns:
        return 0.0
    return trace["grade_pct"].to_numpy(dtype=float) / 100.0


def grade_along(reference: pd.DataFrame, v_mps) -> pd.DataFrame:
    """The trace of speed ``v_mps`` (1 s) driven along the road of the validated trace ``reference``.

    The road's elevation over distance is the reference's (its ``grade_pct`` times the distance of
    each step, piecewise linear between the samples, held beyond its end); the new trace's ``z_m``
    is that elevation at its own sample positions, turned into ``grade_pct`` by
    :func:`validate_trace` (module notes).  Grade work over the new trace is ``m g Δz`` of the road
    between its start and its end.  A flat reference (no ``grade_pct``) gives a flat trace.

    Returns
    -------
    DataFrame with ``t_s`` (from 0), ``v_mps`` and, on a graded road, ``grade_pct``.
    """
    v = np.asarray(v_mps, dtype=float)
    out = pd.DataFrame({"t_s": np.arange(v.size, dtype=float), "v_mps": v})
    if "grade_pct" not in reference.columns:
        return validate_trace(out, "grade_along")
    v_ref = reference["v_mps"].to_numpy(dtype=float)
    ds_ref = step_distance_m(v_ref)
    s_ref = np.concatenate([[0.0], np.cumsum(ds_ref)])
    z_ref = np.concatenate([[0.0], np.cumsum(reference["grade_pct"].to_numpy(dtype=float) / 100.0 * ds_ref)])
    ds = step_distance_m(v)
    s = np.concatenate([[0.0], np.cumsum(ds[:-1])])  # the position of every sample
    return validate_trace(out.assign(z_m=np.interp(s, s_ref, z_ref)), "grade_along", v_max_mps=max(40.0, v.max()))


def _shown(x) -> str:
    """A value for a message: numbers plainly (``nan``, not ``np.float64(nan)``), text quoted."""
    if isinstance(x, numbers.Integral) and not isinstance(x, bool):
        return str(int(x))
    if isinstance(x, numbers.Real):
        return str(float(x))
    return repr(x.item() if isinstance(x, np.generic) else x)


def load_trace(spec: str | Path, v_max_mps: float = 40.0) -> pd.DataFrame:
    """Load a cycle by name (``udds``, ``hwfet``; ``stopgo`` is generated by
    :func:`stop_and_go_trace`) or a CSV file with columns ``t_s, v_mps`` (``#`` starts a comment).

    Raises
    ------
    TraceError
        Naming the file and what was found: an unknown name, a missing file, a directory, a file
        that is not UTF-8 text or not CSV, missing columns (with the columns read), bad values.
    """
    s = str(spec)
    if s.strip().lower() in SYNTHETIC_CYCLES:
        return validate_trace(stop_and_go_trace(), s.strip().lower(), v_max_mps)
    if s.strip().lower() in BUILTIN_CYCLES:
        path, where = builtin_cycle_path(s.strip().lower()), s.strip().lower()
    else:
        path, where = Path(s), s
        if path.suffix.lower() != ".csv" and not path.is_dir():
            raise TraceError(f"unknown cycle '{s}': use one of {list(BUILTIN_CYCLES) + ['stopgo']} "
                             "or a path to a .csv file")
    text = read_text_file(path, "cycle file", "a CSV file with columns t_s, v_mps", error=TraceError)
    try:
        df = pd.read_csv(_io.StringIO(text), comment="#", skipinitialspace=True)
    except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise TraceError(f"{where}: cannot be read as CSV ({' '.join(str(exc).split())})") from exc
    return validate_trace(df, where, v_max_mps)


def resample_trace(t_s, v_mps, dt_s: float = DT_S) -> pd.DataFrame:
    """Resample a trace with increasing times to a uniform grid from its first time (linear)."""
    t = np.asarray(t_s, dtype=float)
    v = np.asarray(v_mps, dtype=float)
    if t.ndim != 1 or t.size != v.size or t.size < 2 or np.any(np.diff(t) <= 0):
        raise TraceError("resample_trace: t_s must be strictly increasing and match v_mps in length")
    grid = np.arange(t[0], t[-1] + 1e-9, dt_s)
    return pd.DataFrame({"t_s": grid - grid[0], "v_mps": np.clip(np.interp(grid, t, v), 0.0, None)})


def stop_and_go_trace(n_stops: int = 6, cruise_mps: float = 15.0, stop_s: int = 25, cruise_s: int = 40,
                      accel_mps2: float = 1.2, decel_mps2: float = 1.5) -> pd.DataFrame:
    """A synthetic urban stop-and-go trace (trapezoidal legs separated by stops), 1 s steps."""
    v: list[float] = [0.0] * stop_s
    for _ in range(n_stops):
        v += list(np.minimum(np.arange(1, 100) * accel_mps2, cruise_mps)[: int(np.ceil(cruise_mps / accel_mps2))])
        v += [cruise_mps] * cruise_s
        v += list(np.maximum(cruise_mps - np.arange(1, 100) * decel_mps2, 0.0)[: int(np.ceil(cruise_mps / decel_mps2))])
        v += [0.0] * stop_s
    return pd.DataFrame({"t_s": np.arange(len(v), dtype=float), "v_mps": np.asarray(v)})
