"""Figures of the corridor study (Stage I): savings per vehicle, an example vehicle, the range sweep."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .plots import plot_timeseries, save_figure  # noqa: E402

__all__ = ["plot_savings", "plot_example", "plot_ranges"]


def plot_savings(veh: pd.DataFrame, path: Path) -> Path:
    """Bar chart of the equivalent-energy saving per vehicle (as the paper's Fig. 6)."""
    fig, ax = plt.subplots(figsize=(10, 3.6))
    s = veh["saving_pct"].to_numpy()
    x = np.arange(1, len(s) + 1)
    ax.bar(x, s, color=np.where(s >= 0, "tab:gray", "tab:red"), width=0.8)
    ax.axhline(float(np.mean(s)), color="tab:blue", lw=1.2, ls="--", label=f"mean {np.mean(s):.1f} %")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("vehicle")
    ax.set_ylabel("energy saving [%]")
    ax.set_title("Stage I: equivalent-energy saving of eco-driving vs baseline twin "
                 "(A/C 26 °C set-point, rule-based split)")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    return save_figure(fig, path, dpi=110)


def plot_example(base_ts: pd.DataFrame, eco_ts: pd.DataFrame, path: Path, title: str = "") -> Path:
    """Speed, SOC and engine speed of one vehicle, baseline vs eco (as the paper's Fig. 7).

    ``base_ts`` and ``eco_ts`` are plant-simulator time series of the two traces.
    """
    runs = {"baseline (twin)": base_ts, "eco-driving (Stage I)": eco_ts}
    panels = [("v_mps", "speed [m/s]"), ("soc_pct", "SOC [%]"), ("eng_speed_rpm", "engine speed [rpm]")]
    return plot_timeseries(runs, path, title=title, panels=panels)


def plot_ranges(table: pd.DataFrame, path: Path) -> Path:
    """Median and mean saving, and vehicles worse than their twins, against the communication range."""
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 3.6))
    for driver, g in table.groupby("twin_driver"):
        g = g.sort_values("comm_range_m")
        ax.plot(g["comm_range_m"], g["median_saving_pct"], marker="o", label=f"median, {driver} twins")
        ax.errorbar(g["comm_range_m"], g["mean_saving_pct"], yerr=g["mean_saving_ci95_pct"], marker="s", ls="--",
                    capsize=3, label=f"mean ± 95 % CI, {driver} twins")
        ax2.plot(g["comm_range_m"], g["n_negative"], marker="o", label=f"{driver} twins")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("communication range [m]")
    ax.set_ylabel("energy saving [%]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax2.set_xlabel("communication range [m]")
    ax2.set_ylabel("vehicles worse than their twin")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7)
    fig.suptitle("Stage I: saving against the communication range")
    fig.tight_layout()
    return save_figure(fig, path, dpi=110)
