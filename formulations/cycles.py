"""Speed traces (drive cycles): loading, validation and resampling.

A trace is a pandas frame with columns ``t_s`` [s] and ``v_mps`` [m/s] at a uniform 1 s step
(Eq. (3) is identified at 1 s).  Built-in cycles ship in ``data/cycles/`` with their source.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
import pandas as pd

from .params import ParameterError

BUILTIN_CYCLES = ("udds", "hwfet")
DT_S = 1.0


class TraceError(ParameterError):
    """A speed trace is malformed."""


def builtin_cycle_path(name: str) -> Path:
    """Path of a built-in cycle CSV."""
    return Path(str(resources.files("hevptm.data").joinpath("cycles", f"{name}.csv")))


def validate_trace(df: pd.DataFrame, where: str = "trace", v_max_mps: float = 40.0) -> pd.DataFrame:
    """Check a speed trace and return it as a clean float frame.

    Raises
    ------
    TraceError
        Naming the column/row and the allowed range when columns are missing, values are
        non-finite or negative or above ``v_max_mps``, or time steps are not uniform 1 s.
    """
    missing = [c for c in ("t_s", "v_mps") if c not in df.columns]
    if missing:
        raise TraceError(f"{where}: missing column(s) {missing}; a trace needs columns t_s [s], v_mps [m/s]")
    if len(df) < 2:
        raise TraceError(f"{where}: needs at least 2 rows, got {len(df)}")
    out = pd.DataFrame({c: pd.to_numeric(df[c], errors="coerce") for c in ("t_s", "v_mps")})
    for c, unit in (("t_s", "s"), ("v_mps", "m/s")):
        bad = ~np.isfinite(out[c].to_numpy())
        if bad.any():
            i = int(np.argmax(bad))
            raise TraceError(f"{where}: {c} must be finite numbers; row {i} is {df[c].iloc[i]!r}")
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
    return out.reset_index(drop=True)


def load_trace(spec: str | Path, v_max_mps: float = 40.0) -> pd.DataFrame:
    """Load a built-in cycle by name (``udds``, ``hwfet``) or a CSV file with ``t_s, v_mps``."""
    s = str(spec)
    if s.lower() in BUILTIN_CYCLES:
        path, where = builtin_cycle_path(s.lower()), s.lower()
    else:
        path, where = Path(s), s
        if path.suffix.lower() != ".csv":
            raise TraceError(f"unknown cycle '{s}': use one of {list(BUILTIN_CYCLES)} or a path to a .csv file")
        if not path.is_file():
            raise TraceError(f"cycle file not found: {s}")
    try:
        df = pd.read_csv(path, comment="#")
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise TraceError(f"{where}: cannot be read as CSV ({exc})") from exc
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
