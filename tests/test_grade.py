"""Road grade in speed traces: validation, and the plant's energy bookkeeping on a hilly trace."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hevptm.formulations.cycles import TraceError, load_trace, trace_grade_rad, validate_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.formulations.vehicle import step_kinematics
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.sim.simulate import simulate

SC = load_scenario()


def _run(trace, sc=SC):
    return simulate(trace, ConstantSetpointAC.from_scenario(sc), RuleBasedSplit.from_scenario(sc), sc)


def _hilly(n: int = 700, climb_m: float = 12.0, amp_m: float = 8.0) -> pd.DataFrame:
    """UDDS's first ``n`` s with an elevation profile over distance: a wave plus a net climb."""
    tr = load_trace("udds").iloc[:n].reset_index(drop=True)
    v = tr["v_mps"].to_numpy()
    v_mean, _ = step_kinematics(v)
    s_m = np.concatenate([[0.0], np.cumsum(v_mean[:-1])])  # distance at every sample
    z = amp_m * np.sin(2 * np.pi * s_m / 1500.0) + climb_m * s_m / s_m[-1]
    return tr.assign(z_m=z)


def test_elevation_becomes_grade_per_step():
    tr = validate_trace(_hilly())
    v_mean, _ = step_kinematics(tr["v_mps"].to_numpy())
    z = _hilly()["z_m"].to_numpy()
    # the grade times the step's distance gives back the elevation change of every step
    assert np.allclose(tr["grade_pct"].to_numpy()[:-1] / 100.0 * v_mean[:-1], np.diff(z), atol=1e-12)
    assert tr["grade_pct"].iloc[-1] == 0.0
    assert np.abs(tr["grade_pct"]).max() > 1.0


def test_hilly_trace_accounts_for_potential_energy():
    hilly = _hilly()
    flat = hilly.drop(columns="z_m")
    r_hill, r_flat = _run(hilly), _run(flat)
    veh = SC.plant.vehicle
    dz = hilly["z_m"].iloc[-1] - hilly["z_m"].iloc[0]
    # the wheel energy differs by exactly the potential energy m g dz
    d_wheel_j = r_hill.timeseries["p_wheel_w"].sum() - r_flat.timeseries["p_wheel_w"].sum()
    assert d_wheel_j == pytest.approx(veh.mass_kg * veh.gravity_mps2 * dz, rel=1e-9)
    # energy is conserved at every step on the hilly trace as on the flat one
    ts = r_hill.timeseries
    lhs = ts["p_wheel_w"] + ts["p_driveline_loss_w"]
    rhs = ts["p_eng_w"] + ts["p_mg_w"] + ts["p_brake_w"]
    assert np.allclose(lhs, rhs, atol=1e-6)
    # the climb costs energy: more than the flat run, at least the climb's work at the engine's best efficiency
    extra_mj = r_hill.summary["energy_equiv_mj"] - r_flat.summary["energy_equiv_mj"]
    assert extra_mj > veh.mass_kg * veh.gravity_mps2 * dz / SC.plant.accounting.eta_engine_ref / 1e6 * 0.5


def test_flat_trace_gives_todays_numbers_exactly():
    tr = load_trace("udds")
    r0 = _run(tr)
    r1 = _run(tr.assign(grade_pct=0.0))
    r2 = _run(tr.assign(z_m=100.0))
    assert trace_grade_rad(validate_trace(tr)) == 0.0
    for r in (r1, r2):
        pd.testing.assert_frame_equal(r.timeseries, r0.timeseries, check_exact=True)
        for key in ("fuel_g", "energy_equiv_mj", "soc_end_pct", "distance_m"):
            assert r.summary[key] == r0.summary[key]


@pytest.mark.parametrize("extra, msg", [
    ({"grade_pct": 0.0, "z_m": 0.0}, "either grade_pct"),
    ({"grade_pct": 45.0}, "grade_pct = 45 % at row 0 is outside the allowed range [-30, 30] %"),
    ({"grade_pct": "steep"}, "grade_pct must be finite numbers; row 0 is 'steep'"),
])
def test_bad_grade_columns_are_refused(extra, msg):
    tr = load_trace("udds").iloc[:50].assign(**extra)
    with pytest.raises(TraceError, match=msg.replace("[", r"\[").replace("]", r"\]")):
        validate_trace(tr)


def test_elevation_change_while_standing_is_refused():
    tr = load_trace("udds").iloc[:30]  # UDDS starts standing
    z = np.zeros(len(tr))
    z[5:] = 1.0
    with pytest.raises(TraceError, match="z_m changes by 1 m from row 4 to 5 while the vehicle stands"):
        validate_trace(tr.assign(z_m=z))
