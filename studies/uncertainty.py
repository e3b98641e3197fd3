"""Uncertainty of a fleet study's mean: the bootstrap over vehicles and seeds.

A corridor study's figure is the mean saving over its vehicles; a sweep repeats each scenario with
several SUMO seeds (each seed its own background traffic).  The 95 % interval of the mean is a
**percentile bootstrap** that resamples the way the data were drawn:

* one seed: vehicles with replacement (the ordinary bootstrap of the mean);
* several seeds: a two-stage (cluster) bootstrap — seeds with replacement, then, within every
  drawn seed, its vehicles with replacement; the statistic is the mean over all drawn vehicles.
  Seeds that differ in their traffic widen the interval, as they should.

The resampling uses its own fixed random generator (:data:`BOOTSTRAP_SEED`), so an interval is
the same number in every run and the result files stay byte-identical.

References
----------
Davison, A. C. and Hinkley, D. V. (1997). *Bootstrap Methods and their Application*, §2.4 (percentile
intervals) and §3.8 (hierarchical data: resample the clusters, then within them). Cambridge
University Press.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["bootstrap_mean_ci", "BOOTSTRAP_SEED", "N_BOOT"]

#: Seed of the resampling generator (fixed: the interval is reproducible).
BOOTSTRAP_SEED = 20190710
#: Bootstrap replicates.
N_BOOT = 10_000


def bootstrap_mean_ci(values, groups=None, level: float = 0.95, n_boot: int = N_BOOT,
                      seed: int = BOOTSTRAP_SEED) -> tuple[float, float, float]:
    """Mean of ``values`` and its percentile-bootstrap interval.

    Parameters
    ----------
    values : array (n,)
        One number per vehicle (e.g. the saving [%]); NaNs are dropped.
    groups : array (n,), optional
        The seed (cluster) of each vehicle; with two or more distinct groups the bootstrap is
        two-stage (see the module docstring).
    level : float
        Coverage, in (0, 1) (default 0.95).
    n_boot : int
        Replicates, >= 100.
    seed : int
        Seed of the resampling generator.

    Returns
    -------
    (mean, lo, hi)
        The sample mean and the interval's bounds [unit of ``values``]; ``lo = hi = nan`` with
        fewer than two values.
    """
    if not 0.0 < level < 1.0:
        raise ValueError(f"level = {level} is outside the allowed range (0, 1)")
    if int(n_boot) < 100:
        raise ValueError(f"n_boot = {n_boot} is outside the allowed range [100, inf)")
    x = np.asarray(values, dtype=float)
    g = np.zeros(len(x), dtype=int) if groups is None else np.asarray(groups)
    if len(g) != len(x):
        raise ValueError(f"groups has {len(g)} entries for {len(x)} values")
    keep = np.isfinite(x)
    x, g = x[keep], g[keep]
    if len(x) == 0:
        return math.nan, math.nan, math.nan
    mean = float(x.mean())
    if len(x) < 2:
        return mean, math.nan, math.nan
    rng = np.random.default_rng(seed)
    labels = sorted(set(g.tolist()), key=str)
    members = [x[g == lab] for lab in labels]
    n_boot = int(n_boot)
    if len(members) == 1:
        idx = rng.integers(0, len(x), size=(n_boot, len(x)))
        means = x[idx].mean(axis=1)
    else:
        n_g = len(members)
        drawn = rng.integers(0, n_g, size=(n_boot, n_g))   # the seeds of each replicate
        sums = np.zeros(n_boot)
        counts = np.zeros(n_boot)
        for j, xs in enumerate(members):                   # every draw of seed j: its own resample
            rows = np.nonzero(drawn == j)[0]
            if len(rows) == 0:
                continue
            inner = xs[rng.integers(0, len(xs), size=(len(rows), len(xs)))].sum(axis=1)
            np.add.at(sums, rows, inner)
            np.add.at(counts, rows, len(xs))
        means = sums / counts
    a = (1.0 - level) / 2.0
    lo, hi = np.quantile(means, [a, 1.0 - a])
    return mean, float(lo), float(hi)
