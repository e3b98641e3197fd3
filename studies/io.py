"""Writing and reading study results — the one way results reach the disk.

* Every file is written **atomically**: the bytes go to a temporary file next to the target
  (``.<name>.<random>.part``), which is renamed over the target only when complete; on any error
  (a full disk included) the temporary file is removed, so a reader never sees half a file and a
  failed write leaves nothing behind.
* JSON is always valid JSON: NumPy scalars become plain numbers and NaN/±inf become ``null``.
* Wall-clock timings are kept out of the result files.  :func:`pop_timings` takes them out of a
  summary by their names (:func:`is_timing_key`) and :func:`write_result` writes them to a
  separate ``timings.json``, so two runs with the same configuration write byte-identical
  results (``timings.json`` aside).
* Figures go the same way (:func:`hevptm.studies.plots.save_figure` renders them in memory).
* :func:`read_json` reads a saved file and names it when it is corrupted.
"""

from __future__ import annotations

import io as _io
import json
import math
import os
import re
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

TIMINGS_FILE = "timings.json"
# pandas >= 3 parses floats exactly by default (and deprecates the option); older pandas needs it
_EXACT_FLOATS = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}

_TIMING_KEY = re.compile(r"(^|_)wall_s$|solve_time|_solve_s$|^real_time_factor$")


class ResultFileError(ValueError):
    """A saved result file is corrupted or cannot be read (the message names the file)."""


def to_plain(x):
    """``x`` with NumPy scalars/arrays as Python objects and non-finite floats as ``None``."""
    if isinstance(x, dict):
        return {str(k): to_plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [to_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return [to_plain(v) for v in x.tolist()]
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(float(x)) else None
    if isinstance(x, Path):
        return str(x)
    return x


def dumps_json(obj) -> str:
    """``obj`` as indented, strictly valid JSON (NaN and ±inf written as ``null``)."""
    return json.dumps(to_plain(obj), indent=2, allow_nan=False) + "\n"


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


_FILE_MODE = 0o666 & ~_umask()


def _write_all(fh, data: bytes) -> None:
    """Write ``data`` to the open temporary file (one place, so tests can simulate a full disk)."""
    fh.write(data)


def atomic_write_bytes(path: Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same directory, then rename.

    On any error the temporary file is removed and the previous content of ``path`` (if any) is
    left untouched.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    try:
        os.fchmod(fd, _FILE_MODE)  # as open() would create it (mkstemp makes it private)
        with os.fdopen(fd, "wb") as fh:
            _write_all(fh, data)
        os.replace(tmp, path)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        if isinstance(exc, OSError) and exc.filename is None:  # e.g. a full disk: name the file
            raise OSError(exc.errno, exc.strerror, str(path)) from exc
        raise
    return path


def is_temporary(name: str) -> bool:
    """True for the name of a temporary file of :func:`atomic_write_bytes` (left by a killed run)."""
    return name.startswith(".") and name.endswith(".part")


def atomic_write_text(path: Path, text: str) -> Path:
    """Write ``text`` (UTF-8) atomically, see :func:`atomic_write_bytes`."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def write_json(path: Path, obj) -> Path:
    """Write ``obj`` as valid JSON (see :func:`dumps_json`), atomically."""
    return atomic_write_text(path, dumps_json(obj))


def csv_text(df: pd.DataFrame, float_format: str | None = "%.6g") -> str:
    """``df`` as the CSV text :func:`write_csv` writes (no index; 6 significant digits by default)."""
    return df.to_csv(index=False, float_format=float_format)


def write_csv(path: Path, df: pd.DataFrame, float_format: str | None = "%.6g") -> Path:
    """Write ``df`` as CSV without its index (6 significant digits by default), atomically."""
    return atomic_write_text(path, csv_text(df, float_format))


def write_parquet(path: Path, df: pd.DataFrame) -> Path:
    """Write ``df`` as Parquet (pyarrow, no index), atomically; the same frame gives the same bytes."""
    buf = _io.BytesIO()
    df.to_parquet(buf, index=False, engine="pyarrow")
    return atomic_write_bytes(path, buf.getvalue())


def is_timing_key(name: str) -> bool:
    """True for a summary key that holds a wall-clock measurement.

    The rule: ``wall_s`` or a name ending in ``_wall_s``; a name containing ``solve_time`` or
    ending in ``_solve_s``; ``real_time_factor``.  Such values change from run to run.
    """
    return bool(_TIMING_KEY.search(name))


def pop_timings(summary: dict) -> dict:
    """Remove the wall-clock entries (:func:`is_timing_key`) from ``summary``, in place; return them."""
    keys = [k for k in summary if is_timing_key(str(k))]
    return {k: summary.pop(k) for k in keys}


def write_result(out_dir: Path, summary: dict, timeseries: pd.DataFrame | None = None,
                 timings: dict | None = None, exact: bool = False) -> list[Path]:
    """Write ``timeseries.csv``, ``timings.json`` (if given) and ``summary.json``; return their paths.

    ``summary.json`` is written last, so its presence marks a complete result.  ``exact`` writes
    the time series with every digit (read back by ``read_csv(..., exact=True)`` to the same
    floats), for results that later stages continue from.
    """
    out_dir = Path(out_dir)
    files = []
    if timeseries is not None:
        files.append(write_csv(out_dir / "timeseries.csv", timeseries, float_format=None if exact else "%.6g"))
    if timings:
        files.append(write_json(out_dir / TIMINGS_FILE, timings))
    files.append(write_json(out_dir / "summary.json", summary))
    return files


def read_json(path: Path, what: str = "saved file"):
    """Read a JSON file; a corrupted one raises :class:`ResultFileError` naming it."""
    path = Path(path)
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError as exc:
        raise ResultFileError(f"{what} {path} is corrupted (not UTF-8 text at byte {exc.start}); "
                              "delete it and re-run") from exc
    except json.JSONDecodeError as exc:
        raise ResultFileError(f"{what} {path} is corrupted (invalid JSON at line {exc.lineno}, column "
                              f"{exc.colno}: {exc.msg}); delete it and re-run") from exc


def read_csv(path: Path, what: str = "saved file", exact: bool = False) -> pd.DataFrame:
    """Read a CSV file written by :func:`write_csv`; a corrupted one raises :class:`ResultFileError`.

    ``exact`` parses floats exactly (round trip), so a frame written with ``float_format=None``
    comes back bit for bit.
    """
    path = Path(path)
    try:
        return pd.read_csv(path, **(_EXACT_FLOATS if exact else {}))
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise ResultFileError(f"{what} {path} is corrupted ({exc}); delete it and re-run") from exc


def markdown_table(df: pd.DataFrame, floatfmt: str = ".4g") -> str:
    """A GitHub-flavoured Markdown table of ``df`` (no external dependency)."""
    cols = list(df.columns)
    lines = ["| " + " | ".join(str(c) for c in cols) + " |", "|" + "---|" * len(cols)]
    for row in df.itertuples(index=False):
        cells = [format(v, floatfmt) if isinstance(v, (float, np.floating)) else str(v) for v in row]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
