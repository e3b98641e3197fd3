"""Run directories: one output directory per run, owned by one command, locked while written.

Every command that writes a directory opens it with :func:`open_run`.  A run directory ``DIR``
holds the results and a bookkeeping folder ``DIR/.hevptm/``:

================================  =============================================================
``.hevptm/run.json``              marker: the command that made ``DIR``, its configuration and
                                  configuration key, the code and data versions, and the files
                                  of the last complete run (``complete: true``)
``.hevptm/lock``                  held with ``fcntl.flock`` while a run writes (the lock dies
                                  with its process, so a killed run never blocks the next one)
``.hevptm/units.json``            saved units of resumable studies: ``{unit name: {"key": key,
                                  "files": {file: SHA-256 of its content}}}``
``.hevptm/stage/``                staged runs write here; moved into ``DIR`` on success
================================  =============================================================

Rules
-----
* The output location is checked before anything is computed: not empty, not a file, no file
  among its parents, writable (:func:`check_output_dir`, :func:`check_output_file`).
* A directory belongs to one command: a run of another command into it, or into a non-empty
  directory that no hevptm run made, is refused (:class:`RunDirError`).
* A directory is written by one run at a time: a second run while the first holds the lock is
  refused at once, naming the holder.
* **Staged** runs (one-shot commands: ``simulate``, ``cabin``, ``powersplit``) write into
  ``RunDir.work`` (the stage); only a successful run moves its files into ``DIR``
  (``summary.json`` files last) and removes the files of the previous run that it did not
  write again.  A failed run leaves ``DIR`` as it was (and removes it if it created it).
* **Resumable** runs (``sequential``, ``corridor``, ``demo``, ``sweep``) write into ``DIR``
  directly, one *unit* at a time.  A unit is reused only if its recorded key equals the key of
  the present configuration (:meth:`RunDir.unit_key`: the unit's inputs, the contents of the data
  files and the code version) **and** its files still have the content recorded with it (a
  truncated or edited file is named and the unit recomputed); otherwise it is recomputed.
* A study records its arguments (:meth:`RunDir.check_arguments`): a re-run with other arguments
  is refused (``corridor``) or told that the results are replaced (``sequential``, ``sweep``).
* A run removes only files it can prove an earlier run wrote: those listed in ``run.json`` and
  those recorded with a unit in ``units.json``, every path resolved against ``DIR`` (so a
  relative ``--out`` is handled like an absolute one); anything else in ``DIR`` is left alone.
* Every file is written atomically (:mod:`hevptm.studies.io`); temporary files and stages left
  by a killed run are removed when the next run opens the directory.  Wall-clock timings go to
  ``timings.json`` files, so everything else is byte-identical between identical runs.

Using it in a study
-------------------
::

    with rundir.open_run(out, "mystudy", config=config.key_dict()) as rd:   # re-entrant in one process
        store = engine.UnitStore(rd, save=write, load=read)   # write(name, result) -> files; read(name)
        for name, inputs in units.items():
            key = rd.unit_key(name, inputs)          # anything that determines the unit's result
            result = store.reuse(name, key)          # the saved unit, if its key and files match
            if result is None:
                store.begin(name)                    # forget the old unit before rewriting it
                result = store.commit(name, key, compute(inputs))   # saved, recorded, read back

(:func:`hevptm.studies.engine.run_units` does this for units that are tasks on an engine.)

Only the process that opened the run (and holds the lock) calls :meth:`~RunDir.start_unit` and
:meth:`~RunDir.finish_unit`; workers may write a unit's files (atomically) but must not.

Why one module of about 730 lines: it is the one owner of an output directory's rules — the
checks of a location, the lock, the marker, the staging, the unit index and the pruning act on
the same state of :class:`RunDir` and depend on each other's order (a stage is committed before
the marker is written; a unit is forgotten before it is rewritten); split, each half would need
the other's internals.
"""

from __future__ import annotations

import dataclasses
import errno
import fcntl
import functools
import hashlib
import json
import math
import os
import shutil
import tempfile
from contextlib import contextmanager
from importlib import metadata, resources
from pathlib import Path
from typing import Iterable, Iterator, Mapping

import numpy as np
import pandas as pd

from . import io

META_DIR = ".hevptm"
FORMAT = 1

# distributions whose version can change a result (the code version includes them)
DEPENDENCIES = ("numpy", "scipy", "pandas", "pyomo", "casadi", "cyipopt-wheels", "highspy", "osqp", "cvxpy",
                "eclipse-sumo", "libsumo")
_CODE_PACKAGES = ("hevptm.formulations", "hevptm.solvers", "hevptm.control", "hevptm.sim", "hevptm.studies")

_HELD: dict[Path, "RunDir"] = {}  # run directories this process has open (re-entrant opening)


class RunDirError(ValueError):
    """An output location cannot be used (the message names it and says what to do)."""


def _open_lock_file(path: Path) -> int:
    """Open (create) the lock file; the first write into a run directory."""
    return os.open(path, os.O_RDWR | os.O_CREAT, 0o644)


# --------------------------------------------------------------------------------------------
# checking output locations (before anything is computed)


def _nearest_existing(p: Path) -> Path:
    for anc in (p, *p.parents):
        if anc.exists() or anc.is_symlink():
            return anc
    return Path(".")


def _unwritable(p: Path) -> str:
    """Why ``p`` cannot be written, for a message."""
    try:
        if os.statvfs(p).f_flag & os.ST_RDONLY:
            return f"{p} is on a read-only file system"
    except OSError:
        pass
    return f"{p} is not writable (permission denied)"


def _check_parents(p: Path, option: str) -> None:
    anc = _nearest_existing(p.parent if p.parent != p else p)
    if not anc.is_dir():
        raise RunDirError(f"{option} {p}: {anc} is a file, not a directory, so {p} cannot be created; "
                          f"choose another {option}")
    if not os.access(anc, os.W_OK | os.X_OK):
        raise RunDirError(f"{option} {p}: cannot create it, {_unwritable(anc)}; choose a writable {option}")


def check_output_dir(path, option: str = "--out") -> Path:
    """Check that ``path`` can serve as an output directory; return it as a :class:`Path`.

    Raises
    ------
    RunDirError
        ``path`` is empty, an existing file, below a file, or not writable.
    """
    s = "" if path is None else str(path)
    if not s.strip():
        raise RunDirError(f"{option} is empty; give a directory for the results")
    p = Path(s).expanduser()
    if p.exists() and not p.is_dir():
        raise RunDirError(f"{option} {p} is an existing file, not a directory; give a new directory "
                          "(or one an earlier run of this command wrote)")
    if p.is_dir():
        if not os.access(p, os.W_OK | os.X_OK):
            raise RunDirError(f"{option} {_unwritable(p)}; choose a writable {option}")
    else:
        _check_parents(p, option)
    return p


def check_output_file(path, suffixes: Iterable[str] = (), option: str = "--out", what: str = "") -> Path:
    """Check that ``path`` can be written as a file (with one of ``suffixes``); return it.

    Raises
    ------
    RunDirError
        ``path`` is empty, an existing directory, below a file, not writable, or its extension
        is not one of ``suffixes`` (``what`` describes the content, for the message).
    """
    s = "" if path is None else str(path)
    if not s.strip():
        raise RunDirError(f"{option} is empty; give a file name")
    p = Path(s).expanduser()
    if p.is_dir():
        raise RunDirError(f"{option} {p} is a directory; give a file name, e.g. {p / ('model' + next(iter(suffixes), ''))}")
    suffixes = tuple(suffixes)
    if suffixes and p.suffix.lower() not in suffixes:
        raise RunDirError(f"{option} {p}: the extension '{p.suffix or '(none)'}' does not match the content"
                          f"{' (' + what + ')' if what else ''}; use a name ending in {' or '.join(suffixes)}")
    if p.exists() and not os.access(p, os.W_OK):
        raise RunDirError(f"{option} {_unwritable(p)}; choose a writable {option}")
    _check_parents(p, option)
    parent = _nearest_existing(p.parent)
    if parent == p.parent:  # the file is written through a temporary file beside it: try one now
        try:
            tempfile.TemporaryFile(dir=parent).close()
        except OSError as exc:
            raise RunDirError(f"{option} {p}: cannot write a file in {parent} ({exc.strerror}); choose another "
                              f"{option}") from None
    return p


# --------------------------------------------------------------------------------------------
# configuration keys


def _canonical(x):
    """A JSON-able, order-independent form of ``x`` that determines it exactly."""
    if x is None or isinstance(x, (bool, str)):
        return x
    if isinstance(x, (int, np.integer)) and not isinstance(x, np.bool_):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, (float, np.floating)):
        return repr(float(x)) if not math.isfinite(float(x)) else float(x)
    if isinstance(x, Path):
        return {"file": str(x), "sha256": file_digest(x)} if x.is_file() else {"path": str(x)}
    if isinstance(x, Mapping):
        return {"dict": sorted(([str(k), _canonical(v)] for k, v in x.items()), key=lambda kv: kv[0])}
    if isinstance(x, (list, tuple)):
        return [_canonical(v) for v in x]
    if isinstance(x, (set, frozenset)):
        return {"set": sorted(json.dumps(_canonical(v), sort_keys=True) for v in x)}
    if isinstance(x, pd.DataFrame):
        h = hashlib.sha256(pd.util.hash_pandas_object(x, index=True).to_numpy().tobytes())
        return {"frame": [list(map(str, x.columns)), list(map(str, x.dtypes)), h.hexdigest()]}
    if isinstance(x, pd.Series):
        h = hashlib.sha256(pd.util.hash_pandas_object(x, index=True).to_numpy().tobytes())
        return {"series": [str(x.name), str(x.dtype), h.hexdigest()]}
    if isinstance(x, np.ndarray):
        a = np.ascontiguousarray(x)
        return {"array": [str(a.dtype), list(a.shape), hashlib.sha256(a.tobytes()).hexdigest()]}
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        return {type(x).__qualname__: {f.name: _canonical(getattr(x, f.name)) for f in dataclasses.fields(x)}}
    raise TypeError(f"cannot fingerprint a {type(x).__name__}; pass numbers, strings, paths, frames, arrays, "
                    "dataclasses or containers of them")


def fingerprint(*parts) -> str:
    """SHA-256 (hex) of ``parts``: equal for equal content, whatever the dict order.

    Numbers, strings, ``None``, paths (a file counts by its content), lists, dicts, sets, NumPy
    arrays, pandas frames and series, and (frozen) dataclasses such as the parameter sets.
    """
    text = json.dumps(_canonical(list(parts)), sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def file_digest(path: Path) -> str:
    """SHA-256 (hex) of a file's content."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _package_dir(name: str) -> Path:
    return Path(str(resources.files(name)))


def _tree_digest(root: Path, keep) -> str:
    h = hashlib.sha256()
    for f in sorted(p for p in root.rglob("*") if p.is_file() and "__pycache__" not in p.parts and keep(p)):
        h.update(f.relative_to(root).as_posix().encode() + b"\0" + file_digest(f).encode() + b"\0")
    return h.hexdigest()


@functools.lru_cache(maxsize=1)
def code_version() -> str:
    """Hash of the package's source files (``formulations``, ``solvers``, ``control``, ``sim``,
    ``studies``) and of the versions of the libraries that can change a result; works without git."""
    parts = [(name, _tree_digest(_package_dir(name), lambda p: p.suffix == ".py")) for name in _CODE_PACKAGES]
    versions = []
    for dist in ("hevptm", *DEPENDENCIES):
        try:
            versions.append((dist, metadata.version(dist)))
        except metadata.PackageNotFoundError:
            versions.append((dist, None))
    return fingerprint(parts, versions)


def data_dir() -> Path:
    """The directory of the packaged data files (``data/``)."""
    return _package_dir("hevptm.data")


#: Folders of ``data/`` that hold inputs named on the command line (sweep specs; ``hevptm reproduce``'s
#: profiles, its short cycle and the numbers of its last full run; the example networks of ``--net``), not
#: study data: a run that uses one counts its content through its arguments, so they stay out of the data
#: version.
INPUT_DATA_DIRS = ("sweeps", "reproduce", "networks")


def data_version() -> str:
    """Hash of the contents of the data files (``data/*.yaml``, cycles, corridor inputs); documentation
    (``*.md``), Python files and the example inputs of :data:`INPUT_DATA_DIRS` do not count.  Computed
    afresh on every call."""
    root = data_dir()
    return _tree_digest(root, lambda p: p.suffix not in (".md", ".py", ".pyc")
                        and p.relative_to(root).parts[0] not in INPUT_DATA_DIRS)


def config_key(command: str, config: Mapping | None = None, files: Iterable[Path] = ()) -> str:
    """The key of a configuration: the command, its arguments, the contents of the data files and
    of ``files`` (e.g. a ``--cycle`` CSV), and the code version."""
    return fingerprint("run", command, dict(config or {}), sorted(str(f) for f in files),
                       [file_digest(Path(f)) for f in sorted(files, key=str)], data_version(), code_version())


# --------------------------------------------------------------------------------------------
# the run directory


class RunDir:
    """An open run directory (made by :func:`open_run`; see the module docstring).

    Attributes
    ----------
    path : Path
        The directory the results end up in.
    work : Path
        Where the run writes: ``path`` itself, or the stage of a staged run.
    command : str
        The command that owns the directory.
    key : str
        The configuration key of this run (:func:`config_key`).
    created : bool
        Whether this run created ``path``.
    """

    def __init__(self, path: Path, command: str, config: Mapping | None, files: Iterable[Path], staged: bool,
                 option: str, reopen: bool = False):
        # absolute, so that every path built from it compares with the files found under it whatever
        # the working directory (a relative --out once made the pruning remove every result)
        self.path = Path(os.path.abspath(Path(path).expanduser()))
        self.command, self.staged, self.option, self.reopen = command, staged, option, reopen
        self.config = io.to_plain(dict(config or {}))
        self.files = [Path(f) for f in files]
        self.key = config_key(command, self.config, self.files)
        self.meta = self.path / META_DIR
        self.work = self.meta / "stage" if staged else self.path
        self.created = False
        self._lock_fd: int | None = None
        self._marker: dict = {}
        self._units: dict[str, dict] = {}
        self._checked: dict[tuple[str, str], bool] = {}  # (unit, key) -> its files are as recorded
        self._owned: list[str] | None = None  # the result files of this run, once pruned
        self._versions: tuple[str, str] | None = None

    # -- opening and closing ------------------------------------------------------------------

    def _refuse_foreign(self) -> None:
        if self.path.is_dir() and not (self.meta / "run.json").exists():
            others = [p.name for p in self.path.iterdir() if p.name != META_DIR]
            if others:
                shown = ", ".join(sorted(others)[:3]) + (", ..." if len(others) > 3 else "")
                raise RunDirError(f"{self.option} {self.path} is not empty ({shown}) and no hevptm run made it; "
                                  f"give a new or empty directory")

    def _open(self) -> None:
        self._refuse_foreign()
        self.created = not self.path.exists()
        try:
            self.meta.mkdir(parents=True, exist_ok=True)
            fd = _open_lock_file(self.meta / "lock")
        except OSError as exc:
            self._cleanup_created()
            if exc.errno in (errno.ENOSPC, errno.EDQUOT):
                raise  # the disk is full: the run failed, the location is fine
            raise RunDirError(f"{self.option} {self.path}: cannot write there ({exc.strerror}); "
                              f"choose a writable {self.option}") from exc
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = os.pread(fd, 200, 0).decode("utf-8", "replace").strip() or "another process"
            busy = exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES)
            if not (busy and self.reopen):
                os.close(fd)
                if busy:
                    raise RunDirError(f"{self.option} {self.path} is in use by another run ({holder}); wait for it "
                                      f"to finish or choose another {self.option}") from exc
                raise
            # a store of units another study is using (--vehicle-run): wait for it, then reuse what it saved
            print(f"  {self.option} {self.path} is in use ({holder}); waiting for it", flush=True)
            fcntl.flock(fd, fcntl.LOCK_EX)
        self._lock_fd = fd
        try:
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"pid {os.getpid()}, hevptm {self.command}\n".encode(), 0)
        except OSError:
            pass  # the holder's name is informative only
        try:
            self._read_state()
            self._clean_stale()
            if self.staged:
                self.work.mkdir(parents=True)
        except BaseException:
            self._release()
            self._cleanup_created()
            raise

    def _read_state(self) -> None:
        mpath = self.meta / "run.json"
        if mpath.exists():
            try:
                self._marker = io.read_json(mpath, "run marker")
            except io.ResultFileError as exc:
                raise RunDirError(f"{exc}; or delete {self.path} or choose another {self.option}") from exc
            if not isinstance(self._marker, dict) or "command" not in self._marker:
                raise RunDirError(f"run marker {mpath} is malformed; delete {self.path} or choose another {self.option}")
            if self._marker["command"] != self.command:
                raise RunDirError(f"{self.option} {self.path} holds the results of `hevptm {self._marker['command']}`; "
                                  f"choose another {self.option} for `hevptm {self.command}`")
            if self.reopen and "config" in self._marker:  # another study adds a unit: the run's own configuration stays
                self.config, self.key = self._marker["config"], self._marker.get("key", self.key)
                self.files = [Path(f) for f in self._marker.get("input_files", {})]
        else:
            self._marker = {"format": FORMAT, "command": self.command, "complete": False, "files": []}
            io.write_json(mpath, self._marker)
        if not self.staged:
            if self._marker.get("complete"):
                io.write_json(mpath, dict(self._marker, complete=False))
            upath = self.meta / "units.json"
            if upath.exists():
                try:
                    units = io.read_json(upath, "unit index")
                    self._units = {str(k): v for k, v in units.items() if _valid_entry(v)} \
                        if isinstance(units, dict) else {}
                except io.ResultFileError as exc:
                    print(f"  {exc.args[0].split(';')[0]}; every unit will be recomputed", flush=True)
                    self._units = {}

    def _clean_stale(self) -> None:
        """Remove what a killed run left: its stage and temporary files (we hold the lock)."""
        shutil.rmtree(self.meta / "stage", ignore_errors=True)
        for root, dirs, files in os.walk(self.path):
            dirs[:] = [d for d in dirs if d != META_DIR and not (Path(root, d, META_DIR)).is_dir()]
            for f in files:
                if io.is_temporary(f):
                    Path(root, f).unlink(missing_ok=True)
        for f in self.meta.iterdir():
            if io.is_temporary(f.name):
                f.unlink(missing_ok=True)

    def _result_files(self) -> list[str]:
        out = []
        for root, dirs, files in os.walk(self.path):  # nested run directories keep their own lists
            dirs[:] = [d for d in dirs if d != META_DIR and not (Path(root, d, META_DIR)).is_dir()]
            out += [Path(root, f).relative_to(self.path).as_posix() for f in files]
        return sorted(out)

    def _commit_stage(self) -> None:
        new = sorted(p.relative_to(self.work).as_posix() for p in self.work.rglob("*") if p.is_file())
        for rel in sorted(new, key=lambda r: (Path(r).name == "summary.json", r)):
            dest = self.path / rel
            dest.parent.mkdir(parents=True, exist_ok=True)
            os.replace(self.work / rel, dest)
        for rel in sorted(set(self._marker.get("files", [])) - set(new)):
            old = self.path / rel
            if old.is_file():
                old.unlink()
                for d in old.parents:
                    if d == self.path or any(d.iterdir()):
                        break
                    d.rmdir()
        shutil.rmtree(self.work, ignore_errors=True)
        self._owned = new

    def _close(self, ok: bool) -> None:
        try:
            if ok:
                if self.staged:
                    self._commit_stage()
                args = self._marker.get("arguments")
                self._marker = {"format": FORMAT, "command": self.command, "complete": True, "key": self.key,
                                "config": self.config, "input_files": {str(f): file_digest(f) for f in self.files},
                                "data_version": data_version(), "code_version": code_version(),
                                "files": self._owned if self._owned is not None else self._result_files()}
                if args is not None:
                    self._marker["arguments"] = args
                io.write_json(self.meta / "run.json", self._marker)
            else:
                if self.staged:
                    shutil.rmtree(self.work, ignore_errors=True)
                self._cleanup_created()
        finally:
            self._release()

    def _cleanup_created(self) -> None:
        """Remove the directory this run created if it holds nothing but bookkeeping."""
        if self.created and self.path.is_dir() and all(p.name == META_DIR for p in self.path.iterdir()):
            shutil.rmtree(self.path, ignore_errors=True)

    def _release(self) -> None:
        if self._lock_fd is not None:
            try:
                os.ftruncate(self._lock_fd, 0)
            except OSError:
                pass
            os.close(self._lock_fd)  # releases the flock
            self._lock_fd = None

    # -- units of resumable runs --------------------------------------------------------------

    def unit_key(self, name: str, *parts) -> str:
        """The key of unit ``name``: its inputs ``parts`` (see :func:`fingerprint`), the contents of
        the data files and the code version (both read once per run)."""
        if self._versions is None:
            self._versions = (data_version(), code_version())
        return fingerprint("unit", name, list(parts), *self._versions)

    def unit_done(self, name: str, key: str) -> bool:
        """True if unit ``name`` was finished with this ``key`` and its files still have the content
        recorded with it (so they can be reused).  A file that is missing, truncated or edited is
        named in a message and the unit counts as not done (it is recomputed)."""
        entry = self._units.get(name)
        if entry is None or entry["key"] != key:
            return False
        if (name, key) not in self._checked:
            why = self._tampered(entry)
            if why:
                print(f"  {name}: {why}; recomputing it", flush=True)
            self._checked[(name, key)] = not why
        return self._checked[(name, key)]

    def _tampered(self, entry: dict) -> str:
        """Why the files of a recorded unit are not what was saved ('' if they are)."""
        files = entry.get("files")
        if not files:
            return "saved without a record of its files' content"
        for rel, digest in sorted(files.items()):
            f = self.path / rel
            if not f.is_file():
                return f"saved file {f} is missing"
            if file_digest(f) != digest:
                return f"saved file {f} differs from what was saved (edited or truncated)"
        return ""

    def unit_recorded(self, name: str) -> bool:
        """True if unit ``name`` was finished with some key (reused only if that key matches)."""
        return name in self._units

    def unit_stale(self, name: str, key: str) -> bool:
        """True if unit ``name`` was finished with another key (another configuration made it)."""
        return name in self._units and self._units[name]["key"] != key

    def start_unit(self, name: str) -> None:
        """Forget unit ``name`` before its files are rewritten (a killed rewrite is then not reused)."""
        if name in self._units:
            del self._units[name]
            self._write_units()

    def finish_unit(self, name: str, key: str, files: Iterable | None = None) -> None:
        """Record unit ``name`` as finished with ``key`` and the content hashes of its ``files``;
        call after its files are written.

        ``files`` (absolute, or relative to the current directory as Python opens them) default to
        every file under ``path / name`` (a unit that is a folder, such as ``cases/baseline``).
        Wall-clock timings (``timings.json``) are not results and not recorded, so the index is the
        same for every run of a configuration.
        """
        if files is None:
            top = self.path / name
            files = [top] if top.is_file() else [p for p in top.rglob("*") if p.is_file() and not io.is_temporary(p.name)]
        rels = sorted({self._relative(f) for f in files if Path(f).name != io.TIMINGS_FILE})
        if not rels:
            raise RunDirError(f"unit {name} has no files to record under {self.path}")
        self._units[name] = {"key": key, "files": {rel: file_digest(self.path / rel) for rel in rels}}
        self._checked[(name, key)] = True
        self._write_units()

    def _write_units(self) -> None:
        io.write_json(self.meta / "units.json", dict(sorted(self._units.items())))

    def _relative(self, f) -> str:
        """``f`` (absolute, or relative to the current directory) relative to :attr:`path`, both
        resolved (symbolic links, ``..``); a file outside the run directory is refused."""
        p = Path(f).expanduser().resolve()
        try:
            return p.relative_to(self.path.resolve()).as_posix()
        except ValueError:
            raise RunDirError(f"{p} is not inside the run directory {self.path}") from None

    def check_arguments(self, arguments: Mapping, refuse: bool = True, what: str = "") -> None:
        """Record the arguments of this run's study; a directory made with other ones is refused
        (``refuse``) or its replacement announced.

        Parameters
        ----------
        arguments : mapping
            What a re-run must repeat to resume this directory (not ``--workers``, ``--quiet``,
            ``--no-plot``, ``--retry-failed``: those may change between runs).
        refuse : bool
            Raise :class:`RunDirError` naming the differing arguments; otherwise print a line saying
            that the results of the other arguments are replaced.
        what : str
            The study's name for messages (default: the command).
        """
        new = json.loads(io.dumps_json(arguments))
        old = self._marker.get("arguments")
        what = what or f"`hevptm {self.command}`"
        if old is not None and old != new:
            diff = "; ".join(_differences(old, new)) or "other arguments"
            if refuse:
                io.write_json(self.meta / "run.json", self._marker)  # the directory stays as it was
                raise RunDirError(f"{self.option} {self.path} holds a {what} run made with other arguments ({diff}); "
                                  f"re-run with those arguments to resume it, or choose another {self.option} "
                                  f"(or delete {self.path}) for this one")
            print(f"  {what}: {self.path} was made with other arguments ({diff}); its results are replaced",
                  flush=True)
        if old != new:
            self._marker["arguments"] = new
            io.write_json(self.meta / "run.json", dict(self._marker, complete=False))

    def prune(self, keep: Iterable, units: Iterable[str] | None = None) -> list[str]:
        """Make the directory hold this run's files: remove the files an earlier run of this
        directory wrote that are not in ``keep``.

        For resumable runs whose result set can shrink (``--no-plot``, a vehicle that failed, units
        of an interrupted run): what an earlier run left and this run neither wrote nor reused goes,
        so the directory ends as an uninterrupted run of this configuration leaves it.  Only files
        this directory's bookkeeping lists are candidates (the ``files`` of ``run.json`` and the
        files recorded with a unit); a file nothing recorded is never removed.  Call at the end of a
        successful run, from the process that holds the lock.

        Parameters
        ----------
        keep : iterable of paths
            Files of this run (absolute, or relative to the current directory as Python opens
            them); each must lie inside :attr:`path`.
        units : iterable of str, optional
            The units of this run; recorded units not among them are forgotten.

        Returns
        -------
        list of str
            The removed files (relative to :attr:`path`).
        """
        kept = {self._relative(f) for f in keep}
        written = set(self._marker.get("files", [])) | {rel for e in self._units.values() for rel in e.get("files") or {}}
        removed = sorted(rel for rel in written - kept if (self.path / rel).is_file())
        for rel in removed:
            (self.path / rel).unlink(missing_ok=True)
        for d in sorted({(self.path / rel).parent for rel in removed}, key=lambda p: len(p.parts), reverse=True):
            for sub in (d, *d.parents):
                if sub == self.path or not sub.is_dir() or any(sub.iterdir()):
                    break
                sub.rmdir()
        if units is not None:
            units = set(units)
            stale = [n for n in self._units if n not in units]
            if stale:
                for n in stale:
                    del self._units[n]
                self._write_units()
        self._owned = sorted(rel for rel in kept if (self.path / rel).is_file())
        return removed


def _valid_entry(v) -> bool:
    """A unit record as :meth:`RunDir.finish_unit` writes it (older records are recomputed)."""
    return isinstance(v, dict) and isinstance(v.get("key"), str) and isinstance(v.get("files") or {}, dict)


def _differences(old, new, where: str = "") -> list[str]:
    """The leaves in which two JSON values differ, as ``name: OLD there, NEW here``."""
    if isinstance(old, dict) and isinstance(new, dict):
        out = []
        for k in sorted(set(old) | set(new)):
            out += _differences(old.get(k), new.get(k), f"{where}.{k}" if where else k)
        return out
    if isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        out = []
        for i, (a, b) in enumerate(zip(old, new)):
            out += _differences(a, b, where if len(old) == 1 else f"{where}[{i}]")
        return out
    if old == new:
        return []
    return [f"{where or 'arguments'}: {json.dumps(old)} there, {json.dumps(new)} here"]


@contextmanager
def open_run(path, command: str, config: Mapping | None = None, files: Iterable[Path] = (), staged: bool = False,
             option: str = "--out", reopen: bool = False) -> Iterator[RunDir]:
    """Open ``path`` as the run directory of ``command`` (see the module docstring).

    Parameters
    ----------
    path : path
        The output directory (checked by :func:`check_output_dir`; created if absent).
    command : str
        The owning command, e.g. ``"sequential"``; another command's directory is refused.
    config : mapping, optional
        What determines the run's results besides the data files and the code (its arguments),
        recorded in the marker and hashed into :attr:`RunDir.key`.
    files : paths, optional
        Input files outside ``data/`` (a ``--cycle`` CSV, a ``--params`` file), hashed by content.
    staged : bool
        Write into :attr:`RunDir.work` and move the files into ``path`` only on success.
    option : str
        The option's name for messages.
    reopen : bool
        Open the (resumable) run directory of ``command`` for another study, to reuse or add units
        (``--vehicle-run``): it keeps the configuration its own run recorded, and waits while
        another run holds it (then reuses what that run saved).

    Opening a directory this process already has open for the same command returns the open
    :class:`RunDir` (so a study function can open the directory its command opened).

    Raises
    ------
    RunDirError
        The location is unusable, belongs to another command or to no hevptm run, or another run
        holds it.
    """
    p = check_output_dir(path, option)
    ident = p.resolve()
    held = _HELD.get(ident)
    if held is not None:
        if held.command != command:
            raise RunDirError(f"{option} {p} is open for `hevptm {held.command}`; choose another {option} "
                              f"for `hevptm {command}`")
        yield held
        return
    rd = RunDir(p, command, config, files, staged, option, reopen)
    rd._open()
    _HELD[ident] = rd
    ok = False
    try:
        yield rd
        ok = True
    finally:
        _HELD.pop(ident, None)
        rd._close(ok)
