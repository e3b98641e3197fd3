"""Fair ranking of compared runs: only feasible runs are ranked, and a SOC difference is charged
twice — at the fixed engine-to-battery factor and at the trip's own marginal value of SOC.

Every study that compares runs ranks them here.  A run's *fixed-factor* equivalent energy is the
simulator's ``energy_equiv_mj`` (SOC change at ``1/(η_eng,ref η_eng→bat)``); its *marginal*
equivalent energy charges the SOC change at the slope of the DP value function at the start SOC
of the same trip (:meth:`hevptm.solvers.dp.DPSolution.marginal_soc_value_j_per_pct`), which is what
a SOC percent is actually worth in fuel on that trip.  Runs that end at the same SOC (within
``soc_tol_pct``) get the same figure both ways; a ranking that differs between the two is flagged.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from hevptm.formulations.battery import marginal_equivalent_energy_j

__all__ = ["marginal_figures", "rank_runs"]


def marginal_figures(summary: dict, value_j_per_pct: float) -> dict:
    """``energy_marginal_mj`` of a simulator summary at the trip's SOC value [J/%], with the value
    and its ratio to the battery energy of one percent (J of fuel per J of battery energy)."""
    fuel_j = summary["fuel_mj"] * 1e6
    e = marginal_equivalent_energy_j(fuel_j, summary["soc_start_pct"], summary["soc_end_pct"], value_j_per_pct)
    return {"energy_marginal_mj": e / 1e6, "soc_value_j_per_pct": float(value_j_per_pct)}


def rank_runs(table: pd.DataFrame, soc_tol_pct: float) -> pd.DataFrame:
    """Add ``rank_fixed``, ``rank_marginal`` (1 = least energy; none for infeasible runs),
    ``same_soc`` (end SOC within ``soc_tol_pct`` [%] of the start; the plant's
    ``accounting.soc_tol_pct``, ``data/prius.yaml``, unless a study says otherwise) and
    ``rank_flip`` (the two ranks differ) to a table with ``energy_equiv_mj``,
    ``energy_marginal_mj``, ``soc_start_pct``, ``soc_end_pct`` and ``feasible``."""
    t = table.copy()
    feas = t["feasible"].astype(bool) if "feasible" in t else pd.Series(True, index=t.index)
    t["same_soc"] = (t["soc_end_pct"] - t["soc_start_pct"]).abs() <= soc_tol_pct + 1e-9
    for col, key in (("rank_fixed", "energy_equiv_mj"), ("rank_marginal", "energy_marginal_mj")):
        r = pd.Series(np.nan, index=t.index)
        r[feas] = t.loc[feas, key].rank(method="min")
        t[col] = r
    t["rank_flip"] = feas & (t["rank_fixed"] != t["rank_marginal"])
    return t
