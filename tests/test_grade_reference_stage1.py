"""Road grade in the global reference DP (``hevptm reference``'s solver and its approach tasks) and in
Stage I's speed-profile fit and planner: the one road-load function, the potential energy charged, and
a flat road giving exactly the numbers of a road without grade."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hevptm.control.ecodrive import approach_grade_rad
from hevptm.control.speed_plan import plan_approach, solve_speed_fit
from hevptm.formulations import speed_profile as sp
from hevptm.formulations.blocks.longitudinal import Arrival, DrivingTask
from hevptm.formulations.params import load_plant
from hevptm.formulations.speed_fit import build_speed_fit_model, grid_start, set_speed_fit_data
from hevptm.formulations.vehicle import step_kinematics, wheel_power_w
from hevptm.solvers.reference_dp import load_grid, solve_reference
from hevptm.studies.joint import JointCase
from hevptm.studies.options import scenario_from_args
from hevptm.studies.reference import Config, approach_road, approach_rows, approach_task

PLANT = load_plant()
MG = PLANT.vehicle.mass_kg * PLANT.vehicle.gravity_mps2
N = 24


def _task(grade_rad=()):
    return DrivingTask(duration_s=N, distance_m=220.0, v0_mps=10.0, v_end_mps=8.0, v_max_mps=14.0,
                       arrivals=(Arrival(200.0, 18.0, 23.0, "W"),), grade_rad=grade_rad)


def _ac():
    return np.full(N, 1500.0), np.full(N, 120.0)


# ------------------------------------------------------------------------------ the reference DP
def test_a_flat_approach_gives_the_reference_of_a_road_without_grade_bit_for_bit():
    g = load_grid("coarse")
    flat = solve_reference(_task(), PLANT, *_ac(), 60.0, g, 0.1)
    zero = solve_reference(_task(grade_rad=np.zeros(N)), PLANT, *_ac(), 60.0, g, 0.1)
    assert zero.value_j == flat.value_j and zero.soc_end_pct == flat.soc_end_pct
    np.testing.assert_array_equal(zero.v_mps, flat.v_mps)


def test_the_reference_on_a_climb_pays_its_potential_energy():
    """A constant 3 % climb over the 220-m approach (6.6 m): the DP's optimum costs more than the flat
    one by more than the potential energy (the engine and the driveline lose on the way), by less than
    four times it (the engine's marginal fuel per W is about 2.4); a 3 % descent costs less."""
    g = load_grid("coarse")
    flat = solve_reference(_task(), PLANT, *_ac(), 60.0, g, 0.1)
    up = solve_reference(_task(grade_rad=np.full(N, 0.03)), PLANT, *_ac(), 60.0, g, 0.1)
    down = solve_reference(_task(grade_rad=np.full(N, -0.03)), PLANT, *_ac(), 60.0, g, 0.1)
    pe_j = MG * 0.03 * 220.0
    assert pe_j < up.value_j - flat.value_j < 4.0 * pe_j
    assert down.value_j < flat.value_j
    x = np.concatenate([[0.0], np.cumsum(step_kinematics(up.v_mps)[0])])
    assert x[-1] == pytest.approx(220.0, abs=1e-9) and x[18] <= 200.0 * up.scale + 1e-9 and x[23] >= 200.0 - 1e-9


def _synthetic_case(grade_pct: float | None):
    """A 50-s trip with three green windows (as tests/test_reference.py's), on a constant grade."""
    v = np.concatenate([np.linspace(6, 11, 8), np.full(22, 11.0), np.linspace(11, 8, 10), np.full(10, 8.0)])
    x = np.concatenate([[0.0], np.cumsum(step_kinematics(v)[0])])
    bars = (Arrival(float(x[3]) + 0.5, 0.0, 6.0, "A"), Arrival(float(x[30]) + 0.5, 26.0, 34.0, "B"),
            Arrival(float(x[45]) + 0.5, 40.0, 49.0, "C"))
    ref = pd.DataFrame({"t_s": np.arange(v.size, dtype=float), "v_mps": v})
    grade = None
    if grade_pct is not None:
        ref = ref.assign(grade_pct=np.full(v.size, grade_pct))
        grade = ref["grade_pct"].to_numpy()
    task = DrivingTask.from_trace(v, v_max_mps=13.0, arrivals=bars, grade_pct=grade)
    return JointCase("synthetic", task, ref, {"source": "cycle"})


@pytest.fixture(scope="module")
def approach_on_a_climb():
    config = Config.from_args({"battery": "eq3", "grids": ["coarse"], "max_approaches": 1, "no_coordinated": True})
    scn = scenario_from_args({"battery": "eq3"})
    out = {}
    for name, g in (("flat", None), ("climb", 2.0)):
        rows = approach_rows(_synthetic_case(g), scn, config, {"vehicle_id": "syn"})
        assert len(rows) == 1 and rows[0]["error"] == "", rows
        out[name] = rows[0]
    return out


def test_the_approach_task_and_road_carry_the_trips_grade():
    case = _synthetic_case(2.0)
    v = case.reference["v_mps"].to_numpy()
    task, k_a = approach_task(case, v, 0)
    assert len(task.grade_rad) == task.duration_s
    # the road's 2 % along the plan (the trip's last step, which has no next sample, is flat)
    assert np.allclose(task.grade_rad, 0.02, atol=1e-12)
    road = approach_road(task, v[k_a:k_a + task.duration_s])
    assert np.allclose(road["grade_pct"], 2.0)
    assert approach_road(approach_task(_synthetic_case(None), v, 0)[0], v) is None  # flat: today's replay


def test_every_method_on_a_graded_approach_is_scored_on_the_grade_and_agrees_with_the_dp(approach_on_a_climb):
    """The DP's own value and the plant's replay of its plan agree on the climb as on the flat (the DP
    saw the plant's grade), and every method's replayed energy rises by more than the potential energy."""
    flat, climb = approach_on_a_climb["flat"], approach_on_a_climb["climb"]
    for r in (flat, climb):
        assert r["reference_coarse_ok"] and r["sequential_ok"]
        gap = abs(r["reference_coarse_dp_mj"] - r["reference_coarse_mj"]) / r["reference_coarse_mj"]
        assert gap < 0.03, r
    pe_mj = MG * 0.02 * climb["distance_m"] / 1e6
    for m in ("sequential", "joint", "reference_coarse"):
        assert climb[f"{m}_mj"] - flat[f"{m}_mj"] > pe_mj, m


# ------------------------------------------------------------------------------ Stage I
def test_the_fits_grade_work_is_the_approachs_potential_energy():
    """At a profile, the grade adds ``M g θ V`` at every energy sample: over the samples, ``M g θ D``."""
    p = sp.ProfileParams(8.0, 11.0, 0.6, 0.15, 30.0)
    theta = 0.04
    dw = sum((wheel_power_w(v, a, PLANT.vehicle, theta) - wheel_power_w(v, a, PLANT.vehicle)) * dt
             for _, v, a, dt in sp.energy_samples(p, 400))
    assert dw == pytest.approx(MG * theta * float(sp.profile_distance(p)), rel=1e-5)
    # the fit's costs: a flat road is exactly the road without grade; a climb costs more than its
    # potential energy at the engine's marginal fuel rate a1 (traction stays positive on it)
    assert sp.approach_cost_j(p, PLANT, grade_rad=0.0) == sp.approach_cost_j(p, PLANT)
    extra = sp.segment_fuel_j(p, PLANT, grade_rad=theta) - sp.segment_fuel_j(p, PLANT)
    assert extra > PLANT.engine.fuel_a1 * MG * theta * float(sp.profile_distance(p))


def test_a_flat_fit_is_todays_and_a_graded_fit_is_optimal_on_its_own_cost():
    flat = solve_speed_fit(8.0, 300.0, 26.0, "speed_up", 17.88, plant=PLANT)
    zero = solve_speed_fit(8.0, 300.0, 26.0, "speed_up", 17.88, plant=PLANT, grade_rad=0.0)
    assert (zero.params, zero.fuel_j, zero.exit_fuel_j) == (flat.params, flat.fuel_j, flat.exit_fuel_j)
    for theta in (0.05, -0.05):
        plan = solve_speed_fit(8.0, 300.0, 26.0, "speed_up", 17.88, plant=PLANT, grade_rad=theta)
        assert plan.limits_ok and abs(plan.distance_error_m) < 1e-6
        assert plan.fuel_j == pytest.approx(sp.segment_fuel_j(plan.params, PLANT, grade_rad=theta), rel=1e-12)
        # the graded fit's optimum is no worse, on the graded cost, than the flat fit's profile or the grid start
        graded_cost = sp.approach_cost_j(plan.params, PLANT, grade_rad=theta)
        assert graded_cost <= sp.approach_cost_j(flat.params, PLANT, grade_rad=theta) * (1 + 1e-6)
        lim = sp.DrivingLimits(17.88)
        vp, m, n = grid_start(8.0, 300.0, 26.0, (8.0, 17.88), lim, PLANT, grade_rad=theta)
        start = sp.ProfileParams(8.0, vp, m, n, 26.0)
        assert graded_cost <= sp.approach_cost_j(start, PLANT, grade_rad=theta) * (1 + 1e-6)
    up = solve_speed_fit(8.0, 300.0, 26.0, "speed_up", 17.88, plant=PLANT, grade_rad=0.05)
    assert up.cost_j > flat.cost_j + PLANT.engine.fuel_a1 * MG * 0.05 * 300.0


def test_a_flat_model_refuses_a_grade_in_one_line():
    mdl = build_speed_fit_model(plant=PLANT)
    assert not hasattr(mdl, "grade")
    with pytest.raises(sp.ProfileInputError, match="built for a flat road"):
        set_speed_fit_data(mdl, 10.0, 300.0, 22.0, sp.DrivingLimits(20.0), PLANT, grade_rad=0.02)
    with pytest.raises(sp.ProfileInputError, match="grade_rad = 0.5 .*outside the allowed range"):
        plan_approach(10.0, 300.0, 20.0, 30.0, 0.0, 17.88, 2.0, plant=PLANT, grade_rad=0.5)


def test_the_planner_takes_the_approachs_mean_grade():
    """The eco controller's grade of an approach is the road's rise to the stop bar over the distance."""
    def z(s):
        return 0.03 * np.minimum(np.asarray(s, float), 500.0)   # 3 % up to 500 m, flat after

    assert approach_grade_rad(z, 100.0, 300.0) == pytest.approx(0.03, rel=1e-12)
    assert approach_grade_rad(z, 400.0, 200.0) == pytest.approx(0.015, rel=1e-12)
    kw = dict(plant=PLANT, later_windows=((60.0, 90.0),))
    flat = plan_approach(10.0, 300.0, 20.0, 40.0, 0.0, 17.88, 2.0, **kw)
    same = plan_approach(10.0, 300.0, 20.0, 40.0, 0.0, 17.88, 2.0, grade_rad=0.0, **kw)
    assert (same.profile_type, same.params, same.fuel_j) == (flat.profile_type, flat.params, flat.fuel_j)
    up = plan_approach(10.0, 300.0, 20.0, 40.0, 0.0, 17.88, 2.0, grade_rad=approach_grade_rad(z, 100.0, 300.0), **kw)
    assert up.limits_ok and up.fuel_j > flat.fuel_j
