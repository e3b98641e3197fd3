"""``hevptm cabin-preview`` on the unit store: every run of the curve a keyed, resumable unit."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import load_ac_preview
from hevptm.studies import cabin_preview, engine, io, protocol
from hevptm.studies.cli import main


class NoCompute(engine.Engine):
    """An engine that refuses every task: a run on it may only reuse saved units."""

    def submit(self, fn, *args, **kwargs):
        raise AssertionError(f"a unit was recomputed: {kwargs.get('key')}")


class Stop(RuntimeError):
    pass


@pytest.fixture()
def trace_csv(tmp_path):
    """60 s of UDDS with a Stage I command (``v_cmd_mps``, a smoothed speed) as the plan."""
    tr = load_trace("udds").iloc[:60].reset_index(drop=True)
    tr["v_cmd_mps"] = np.clip(tr["v_mps"].rolling(9, center=True, min_periods=1).mean(), 0.0, None)
    path = tmp_path / "trace_eco.csv"
    tr.to_csv(path, index=False)
    return path


_REAL_UNIT = cabin_preview.preview_unit


def _recording(monkeypatch, calls, stop_at=None):
    real = _REAL_UNIT

    def unit(trace, options, **kw):
        if stop_at is not None and options == stop_at:
            raise Stop("stopped")
        calls.append(dict(options))
        return real(trace, options, **kw)

    monkeypatch.setattr(cabin_preview, "preview_unit", unit)


def test_a_stopped_run_resumes_and_a_changed_option_is_not_reused(tmp_path, trace_csv, monkeypatch):
    out = tmp_path / "run"
    lv = load_ac_preview()
    n_runs = 4 + len(lv.noise_std_levels_mps) + len(lv.lag_levels_s)   # PI, none, exact, plan, noise, lag
    last = {"preview": "exact", "lag_s": float(lv.lag_levels_s[-1])}
    config = cabin_preview.Config(cycle=str(trace_csv), no_plot=True, quiet=True)

    calls: list = []
    _recording(monkeypatch, calls, stop_at=last)
    with pytest.raises(Stop):
        protocol.execute(cabin_preview.run, config, out)
    assert len(calls) == n_runs - 1
    saved = sorted(p.parent.name for p in (out / "runs").glob("*/summary.json"))
    assert len(saved) == n_runs - 1 and "plan" in saved and "pi" in saved
    assert not (out / "summary.json").exists() and not (out / "preview_curve.csv").exists()

    calls.clear()
    _recording(monkeypatch, calls)
    s1 = protocol.execute(cabin_preview.run, config, out)
    assert calls == [last]                                          # only the unfinished unit
    curve = pd.read_csv(out / "preview_curve.csv")
    assert len(curve) == n_runs and curve["run"].iloc[0].startswith("PI")
    assert set(curve["preview"]) == {"-", "none", "exact", "plan"}
    assert (curve["failed_solves"] == 0).all()
    assert s1["saving_split_pct_points"]["total"] == pytest.approx(
        float(curve.loc[curve["run"] == "H-MPC, exact preview", "ac_energy_saving_pct"].iloc[0]))
    before = (out / "summary.json").read_bytes()

    # the same configuration again: every unit reused, the same bytes
    s_again = protocol.execute(cabin_preview.run, config, out, engine=NoCompute())
    assert (out / "summary.json").read_bytes() == before
    assert io.dumps_json(s_again) == io.dumps_json(s1)

    # another scheduling period: every H-MPC unit recomputed, the PI (which it does not change) reused
    calls.clear()
    s2 = protocol.execute(cabin_preview.run, config.replace(sched_period=2), out)
    assert len(calls) == n_runs - 1 and {"controller": "constant"} not in calls
    assert s2["sched_period_s"] == 2
    assert s2["baseline_ac_energy_mj"] == s1["baseline_ac_energy_mj"]
    assert s2["rows"][2]["ac_energy_mj"] != s1["rows"][2]["ac_energy_mj"]

    # the same trace without its plan: the other runs' inputs are unchanged (reused), the plan's
    # unit is gone from the curve and from the directory
    pd.read_csv(trace_csv).drop(columns="v_cmd_mps").to_csv(trace_csv, index=False)
    calls.clear()
    protocol.execute(cabin_preview.run, config.replace(sched_period=2), out)
    assert calls == []
    assert not (out / "runs" / "plan" / "summary.json").exists()    # (its timings.json is no result)
    assert len(pd.read_csv(out / "preview_curve.csv")) == n_runs - 1


@pytest.mark.parametrize("argv, word", [
    (["--sched-period", "0"], "--sched-period"),
    (["--dt-sched", "0.1"], "dt_sched_s"),
    (["--cycle", "no_such_trace.csv"], "no_such_trace.csv"),
    (["--cycle", "nedc"], "unknown cycle"),
    (["--workers", "0"], "--workers"),
])
def test_bad_options_are_refused_in_one_line_before_anything_is_written(tmp_path, capsys, argv, word):
    out = tmp_path / "x"
    assert main(["cabin-preview", *argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and word in err[0]
    assert not out.exists()
