"""The H-MPC's speed preview (removed, degraded) and its shifted warm start."""

import numpy as np
import pandas as pd
import pyomo.environ as pyo
import pytest

from hevptm.control.hmpc import HMPCController, shift_permutation
from hevptm.control.preview import degrade_speed, preview_error_mps, speed_preview
from hevptm.control.baseline import RuleBasedSplit
from hevptm.formulations.ac_mpc import eta_preview
from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import ParameterError, load_ac_preview
from hevptm.formulations.scenario import load_scenario
from hevptm.sim.simulate import simulate
from hevptm.solvers.ipopt_bridge import PersistentIpopt
from hevptm.studies import cabin as cabin_study
from hevptm.studies.cabin_preview import load_plan, run_preview
from hevptm.studies.cli import main


def test_degrade_speed_lag_noise_and_clip():
    v = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0])
    np.testing.assert_array_equal(degrade_speed(v, lag_s=2), [0.0, 0.0, 0.0, 1.0, 2.0, 3.0])
    a = degrade_speed(v, noise_std_mps=3.0, noise_corr_s=10.0, seed=4)
    b = degrade_speed(v, noise_std_mps=3.0, noise_corr_s=10.0, seed=4)
    np.testing.assert_array_equal(a, b)  # seeded
    assert np.all(a >= 0.0) and not np.array_equal(a, v)
    assert not np.array_equal(a, degrade_speed(v, noise_std_mps=3.0, noise_corr_s=10.0, seed=5))
    assert np.all(degrade_speed(v, noise_std_mps=3.0, seed=1, v_max_mps=2.5) <= 2.5)


def test_preview_error_exact_zero_none_and_lag_positive():
    v = load_trace("udds", 40.0)["v_mps"].to_numpy()
    assert preview_error_mps(v, v, 180.0) == 0.0
    e_none = preview_error_mps(None, v, 180.0)
    e_lag = preview_error_mps(degrade_speed(v, lag_s=15), v, 180.0)
    assert e_none > e_lag > 0.0


def test_speed_preview_refuses_bad_options():
    v = np.ones(10)
    assert speed_preview("none", v) is None
    with pytest.raises(ParameterError, match="allowed"):
        speed_preview("perfect", v)
    with pytest.raises(ParameterError, match="needs the Stage I plan"):
        speed_preview("plan", v)
    with pytest.raises(ParameterError, match="nothing to degrade"):
        speed_preview("none", v, lag_s=5)
    with pytest.raises(ParameterError, match="lag_s"):
        speed_preview("exact", v, lag_s=-1)
    assert load_ac_preview().noise_corr_s > 0


def test_no_preview_holds_the_current_eta():
    sc = load_scenario()
    tr = load_trace("udds", sc.plant.vehicle.speed_limit_mps).iloc[:40].reset_index(drop=True)
    ctrl = HMPCController.from_scenario(None, sc)
    res = simulate(tr, ctrl, RuleBasedSplit.from_scenario(sc), sc)
    log = ctrl.log_frame()
    assert log["sched_ok"].all() and log["pilot_ok"].all()
    # the held preview: eta of the simulator's current step speed over the whole horizon
    obs = {"v_mps": 12.0}
    eta = ctrl._eta(5, 30, obs)
    assert np.ptp(eta) == 0.0 and eta[0] > 1.0
    assert res.summary["ac_energy_mj"] > 0


def test_shift_permutation_moves_time_indexed_entries_and_keeps_the_tail():
    m = pyo.ConcreteModel()
    m.K = pyo.RangeSet(0, 5)
    m.x = pyo.Var(m.K)
    m.s = pyo.Var()
    comps = [m.x[i] for i in m.K] + [m.s]
    perm = shift_permutation(comps, 1, 2)
    # entries 0..2 take their successor; the last two (4, 5) and entry 3 (the junction) keep theirs
    np.testing.assert_array_equal(perm, [1, 2, 3, 3, 4, 5, 6])
    np.testing.assert_array_equal(shift_permutation(comps, 2, 0), [2, 3, 4, 5, 5, 5, 6])


def test_permute_warm_start_reorders_the_stored_solution():
    m = pyo.ConcreteModel()
    m.x = pyo.Var([0, 1], bounds=(0, 10), initialize=1.0)
    m.c = pyo.Constraint(expr=m.x[0] + m.x[1] >= 3)
    m.o = pyo.Objective(expr=(m.x[0] - 1) ** 2 + (m.x[1] - 4) ** 2)
    opt = PersistentIpopt(m)
    assert opt.permute_warm_start([1, 0], [0]) is False  # nothing stored yet
    opt.solve(m)
    before = opt._warm.x.copy()
    assert opt.permute_warm_start([1, 0], [0]) is True
    np.testing.assert_array_equal(opt._warm.x, before[[1, 0]])
    with pytest.raises(ValueError, match="perm_x"):
        opt.permute_warm_start([0], [0])


def test_cabin_preview_refuses_bad_options_in_one_line(tmp_path, capsys):
    assert main(["cabin-preview", "--sched-period", "0", "--out", str(tmp_path / "a")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--sched-period" in err[0]
    assert main(["cabin-preview", "--dt-sched", "0.1", "--out", str(tmp_path / "b")]) == 2
    assert "dt_sched_s" in capsys.readouterr().err
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_plan_preview_shows_the_plan_while_the_plant_drives_the_trace(monkeypatch):
    """``preview="plan"``: the H-MPC is given the Stage I plan's speeds (not the driven ones), the
    plant drives the as-driven trace, and the A/C it runs differs from the exact-preview run."""
    sc = load_scenario()
    tr = load_trace("udds", sc.plant.vehicle.speed_limit_mps).iloc[:80].reset_index(drop=True)
    v = tr["v_mps"].to_numpy()
    plan = np.clip(tr["v_mps"].rolling(15, center=True, min_periods=1).mean().to_numpy(), 0.0, None)
    assert not np.allclose(plan, v)
    seen = []

    class Recording(HMPCController):
        def __init__(self, preview, *args, **kwargs):
            seen.append(None if preview is None else np.array(preview, dtype=float, copy=True))
            super().__init__(preview, *args, **kwargs)
            seen_ctrl.append(self)

    seen_ctrl = []
    monkeypatch.setattr(cabin_study, "HMPCController", Recording)
    ts_plan, s_plan = run_preview(tr, preview="plan", plan=plan, scenario=sc)
    ts_exact, s_exact = run_preview(tr, preview="exact", scenario=sc)
    shown_plan, shown_exact = seen
    np.testing.assert_array_equal(shown_plan, plan)       # the MPC receives the plan's speeds ...
    assert not np.allclose(shown_plan, v)                 # ... not the driven ones
    np.testing.assert_array_equal(shown_exact, v)
    k = np.arange(len(v))
    np.testing.assert_allclose(seen_ctrl[0].v_preview(k), eta_preview(plan))  # and schedules with them
    # the plant drives the as-driven trace in both runs
    np.testing.assert_array_equal(ts_plan["v_mps"].to_numpy(), ts_exact["v_mps"].to_numpy())
    np.testing.assert_allclose(ts_plan["v_mps"].to_numpy()[:len(v)], v)
    h = sc.controllers.ac_mpc.h_long_s
    assert s_plan["preview"] == "plan" and s_exact["preview_error_mps"] == 0.0
    assert s_plan["preview_error_mps"] == pytest.approx(preview_error_mps(plan, v, h)) and s_plan["preview_error_mps"] > 0.1
    assert s_plan["failed_solves"] == 0 and s_exact["failed_solves"] == 0
    # another preview, another A/C: the plan-preview run's compressor energy is not the exact one's
    assert abs(s_plan["ac_energy_mj"] - s_exact["ac_energy_mj"]) > 1e-3 * s_exact["ac_energy_mj"]
    assert not np.allclose(ts_plan["p_ac_w"].to_numpy(), ts_exact["p_ac_w"].to_numpy())


def test_load_plan_reads_the_stage_i_command_as_the_plan(tmp_path):
    t = np.arange(6.0)
    v = np.array([0.0, 1.0, 2.0, 3.0, 3.0, 2.0])
    cmd = np.array([0.0, 1.5, np.nan, 3.5, 3.0, 1.0])
    path = tmp_path / "trace_eco.csv"
    pd.DataFrame({"t_s": t, "v_mps": v, "v_cmd_mps": cmd}).to_csv(path, index=False)
    trace, plan = load_plan(path)
    np.testing.assert_array_equal(trace["v_mps"].to_numpy(), v)
    np.testing.assert_array_equal(plan, [0.0, 1.5, 2.0, 3.5, 3.0, 1.0])  # a missing command: the driven speed
    pd.DataFrame({"t_s": t, "v_mps": v}).to_csv(path, index=False)
    assert load_plan(path)[1] is None
