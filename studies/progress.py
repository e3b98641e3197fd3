"""Progress on long runs: a bar with ETA (tqdm, on stderr) and one-line messages that do not break it.

Every run that can take more than a few seconds shows a bar: the corridor study and the sweep
(one step per finished task: a SUMO run or a vehicle's scoring), the sequential study (one per
case) and the power-split MILP (:class:`MIPProgress`, elapsed time against the time limit with
the gap so far).  The bar is **off** with ``--quiet`` and whenever stderr is not a terminal (a
log file, CI, a pipe), so files and logs never hold bar frames.  Messages (:func:`say`) go to
stdout, above the bar; ``--quiet`` silences them too.

Usage::

    with progress.bar(total=len(tasks), desc="corridor", quiet=args.quiet) as pb:
        for t in tasks:
            ...
            pb.update()
            progress.say(f"vehicle {vid}: saving {s:.1f} %", quiet=args.quiet)
"""

from __future__ import annotations

import math
import sys

from tqdm import tqdm

__all__ = ["enabled", "bar", "say", "MIPProgress"]


def enabled(quiet: bool = False, stream=None) -> bool:
    """Whether a bar is shown: not ``quiet`` and ``stream`` (default stderr) is a terminal."""
    stream = sys.stderr if stream is None else stream
    try:
        return not quiet and bool(stream.isatty())
    except (AttributeError, ValueError):  # closed or replaced streams
        return False


def bar(total: int | float | None = None, desc: str = "", *, quiet: bool = False, unit: str = "task",
        stream=None, **kw) -> tqdm:
    """A tqdm bar on stderr with ETA, disabled as :func:`enabled` says; a context manager.

    ``total`` may grow while it runs (``pb.total += n; pb.refresh()``), e.g. when a retried
    task is added.
    """
    stream = sys.stderr if stream is None else stream
    return tqdm(total=total, desc=desc, unit=unit, file=stream, disable=not enabled(quiet, stream),
                dynamic_ncols=True, smoothing=0.1, **kw)


def say(message: str, *, quiet: bool = False) -> None:
    """Print ``message`` on stdout above any active bar (nothing with ``quiet``)."""
    if not quiet:
        tqdm.write(message, file=sys.stdout)
        sys.stdout.flush()


class Steps:
    """A bar over a study's phases, with each phase's line printed above it.

    ``steps(message)`` ends the phase before (the bar advances) and prints ``prefix + message``;
    leaving the ``with`` block ends the last one.  ``total`` is an estimate made before the run
    (phases that turn out not to apply leave it short; on a normal exit the bar is completed).
    With ``quiet`` neither bar nor lines are shown; when stderr is not a terminal only the lines.
    """

    def __init__(self, total: int, desc: str, *, quiet: bool = False, prefix: str = ""):
        self.quiet, self.prefix = quiet, prefix
        self.started = self.done = 0  # phases begun and ended (a disabled bar counts nothing itself)
        self.pb = bar(total, desc, quiet=quiet, unit="step")

    def _end_phase(self) -> None:
        if self.started > self.done:
            self.done += 1
            self.pb.update(1)

    def __call__(self, message: str) -> None:
        self._end_phase()
        self.started += 1
        say(self.prefix + message, quiet=self.quiet)

    def __enter__(self) -> "Steps":
        return self

    def __exit__(self, exc_type, exc, tb) -> bool:
        self._end_phase()
        if exc_type is None:
            self.pb.total = self.done
            self.pb.refresh()
        self.pb.close()
        return False


class MIPProgress:
    """Progress of a MILP solve: elapsed time against the time limit, with incumbent, bound and gap.

    Pass an instance as ``solve_mip(..., progress=MIPProgress(time_limit_s))``; the solver calls
    it with HiGHS's callback data (``time_s`` [s], ``incumbent_j`` and ``bound_j`` [J] in the
    model's scaled units, ``gap`` (fraction), ``nodes``) and once with ``done=True``.  The ETA is
    the time limit's (an upper bound: the solve stops earlier once the gap target is met).

    Parameters
    ----------
    time_limit_s : float
        The solve's time limit [s].
    rel_gap : float
        The gap target (fraction), shown beside the gap.
    quiet : bool
        No bar.
    desc : str
        Label of the bar.
    """

    def __init__(self, time_limit_s: float, rel_gap: float = 0.005, quiet: bool = False, desc: str = "MILP"):
        self.time_limit_s = float(time_limit_s)
        self.rel_gap = float(rel_gap)
        self._bar = bar(total=round(self.time_limit_s, 1), desc=desc, quiet=quiet, unit="s",
                        bar_format="{l_bar}{bar}| {n:.0f}/{total:.0f} s [{elapsed}<{remaining}{postfix}]")
        self.events = 0

    def __call__(self, time_s: float = 0.0, gap: float = math.nan, nodes: int | None = None, done: bool = False,
                 **_) -> None:
        self.events += 1
        if self._bar.disable:
            return
        t = min(float(time_s), self.time_limit_s)
        if t > self._bar.n:
            self._bar.update(t - self._bar.n)
        gap_txt = f"{100 * gap:.2f}%" if math.isfinite(gap) else "-"
        self._bar.set_postfix_str(f"gap {gap_txt} (target {100 * self.rel_gap:.2g}%)"
                                  + (f", {nodes} nodes" if nodes is not None else ""), refresh=False)
        if done:
            self._bar.close()

    def close(self) -> None:
        self._bar.close()
