"""Stage III DP: correctness of the fast kernel, replay, terminal condition, grid convergence, errors."""

from functools import partial
from unittest import mock

import numpy as np
import pytest

from hevptm.formulations import powertrain as pt
from hevptm.formulations.cycles import load_trace, stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import ConstantSetpointAC
from hevptm.solvers import dp as dp_module
from hevptm.solvers import dp_kernels
from hevptm.solvers.dp import TerminalInfeasibleError, solve_dp
from hevptm.sim.replay import baseline_loads
from hevptm.sim.simulate import InfeasibleDemandError, simulate


SC = load_scenario()
PLANT, SOC0 = SC.plant, SC.initial.soc_pct


@pytest.fixture(scope="module")
def short():
    trace = stop_and_go_trace(n_stops=3)
    return trace, baseline_loads(trace, SC)


@pytest.fixture(scope="module")
def plant():
    return PLANT


@pytest.mark.parametrize("grid", ["lattice", "pmg"])
def test_fast_kernel_equals_reference(short, grid):
    _, L = short
    kw = dict(n_soc=201, soc_range_pct=(50.0, 70.0), control_grid=grid, n_pmg=41)
    a = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, kernel="fast", **kw)
    b = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, kernel="reference", **kw)
    assert a.objective_j == pytest.approx(b.objective_j, rel=1e-9)
    for k in (0, len(L["p_trac_w"]) // 2, len(L["p_trac_w"]) - 1):
        fa, fb = np.isfinite(a.ctg[k].J), np.isfinite(b.ctg[k].J)
        assert np.array_equal(fa, fb)
        np.testing.assert_allclose(a.ctg[k].J[fa], b.ctg[k].J[fb], rtol=1e-9)


def test_dp_beats_rule_and_replay_respects_terminal_and_eq3(short, plant):
    trace, L = short
    sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.1, soc_tol_pct=0.1)
    ctl = sol.controller()
    res = simulate(trace, ConstantSetpointAC.from_scenario(SC), ctl, SC)
    base = L["result"].summary["energy_equiv_mj"]
    assert res.summary["energy_equiv_mj"] < base
    assert abs(res.summary["soc_end_pct"] - 60.0) <= 0.1 + 1e-9
    assert ctl.load_mismatch_w < 1e-6 and not ctl.infeasible_steps
    # the replay is the DP's value up to the interpolation of the cost-to-go
    assert res.summary["energy_equiv_mj"] * 1e6 == pytest.approx(sol.objective_j, rel=2e-3)
    ts = res.timeseries
    soc = pt.soc_trajectory_pct(60.0, ts["p_mg_w"].to_numpy(), ts["p_ac_w"].to_numpy(), plant.battery)
    np.testing.assert_allclose(ts["soc_pct"].to_numpy(), soc[:-1], atol=1e-9)
    assert res.summary["soc_end_pct"] == pytest.approx(soc[-1], abs=1e-9)
    assert set(np.unique(ts["engine_on"])) <= {0, 1}


def test_terminal_cost_mode_runs(short):
    _, L = short
    sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.2, terminal="cost", soc_range_pct=(40, 80))
    e = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.2, terminal="equal", soc_range_pct=(40, 80))
    assert sol.objective_j <= e.objective_j + 1e-6     # the constraint can only raise the optimum


def test_grid_convergence(short):
    trace, L = short
    e = []
    for step in (0.2, 0.1, 0.05):
        sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=step, soc_range_pct=(45, 75))
        e.append(simulate(trace, ConstantSetpointAC.from_scenario(SC), sol.controller(), SC).summary["energy_equiv_mj"])
    assert abs(e[2] - e[1]) / e[2] < 0.005


def test_narrow_terminal_window_inside_one_cell(short):
    trace, L = short
    sol = solve_dp(L["p_trac_w"][:120], L["p_ac_w"][:120], PLANT, SOC0, soc_step_pct=0.5, soc_tol_pct=0.02, n_sub=32,
                   soc_range_pct=(50, 70))
    out = sol.rollout()
    assert abs(out["soc_pct"][-1] - 60.0) <= 0.02 + 1e-9
    with pytest.raises(ValueError, match="soc_tol_pct"):
        solve_dp(L["p_trac_w"][:120], L["p_ac_w"][:120], PLANT, SOC0, soc_step_pct=0.5, soc_tol_pct=0.02, n_sub=4)


def test_infeasible_demand_names_second_and_limit(short):
    _, L = short
    p = L["p_trac_w"].copy()
    p[37] = 130e3
    with pytest.raises(InfeasibleDemandError, match=r"t = 37 s.*engine max"):
        solve_dp(p, L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.5)


def test_unreachable_terminal_soc(short):
    _, L = short
    with pytest.raises(TerminalInfeasibleError, match="terminal SOC window"):
        solve_dp(L["p_trac_w"][:60], L["p_ac_w"][:60], PLANT, SOC0, soc_step_pct=0.5, soc_final_pct=90.0)


def test_bad_arguments(short):
    _, L = short
    with pytest.raises(ValueError, match="terminal"):
        solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, terminal="free")
    with pytest.raises(ValueError, match="soc0_pct"):
        solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, 99.0)
    bad = L["p_ac_w"].copy()
    bad[3] = np.nan
    with pytest.raises(ValueError, match="step 3"):
        solve_dp(L["p_trac_w"], bad, PLANT, SOC0)


# ------------------------------------------------------------------ compiled kernel vs reference
SC_PHYS = load_scenario("physical")


@pytest.fixture(scope="module")
def udds():
    trace = load_trace("udds", PLANT.vehicle.speed_limit_mps)
    return {"eq3": baseline_loads(trace, SC), "physical": baseline_loads(trace, SC_PHYS)}


def _same_cost_to_go(a, b, rtol):
    for k in range(len(a.ctg)):
        fa, fb = np.isfinite(a.ctg[k].J), np.isfinite(b.ctg[k].J)
        assert np.array_equal(fa, fb), k
        scale = float(np.abs(b.ctg[k].J[fb]).max()) if fb.any() else 0.0     # errors scale with the largest cost
        np.testing.assert_allclose(a.ctg[k].J[fa], b.ctg[k].J[fb], rtol=rtol, atol=rtol * scale)
        assert a.ctg[k].b_lo == pytest.approx(b.ctg[k].b_lo, abs=1e-12)
        assert a.ctg[k].b_hi == pytest.approx(b.ctg[k].b_hi, abs=1e-12)


@pytest.mark.parametrize("step", [0.2, 0.1, 0.05])
def test_compiled_kernel_equals_reference_on_udds(udds, step):
    L = udds["eq3"]
    a = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=step)
    b = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=step, kernel="reference")
    assert a.kernel == "compiled" and b.kernel == "reference" and a.control_grid == b.control_grid == "lattice"
    assert a.objective_j == pytest.approx(b.objective_j, rel=1e-9)
    _same_cost_to_go(a, b, 1e-9)


@pytest.mark.parametrize("grid,step", [("lattice", 0.5), ("lattice", 0.1), ("pmg", 0.5), ("pmg", 0.2)])
def test_compiled_kernel_equals_reference_on_a_short_cycle(short, grid, step):
    _, L = short
    kw = dict(soc_step_pct=step, control_grid=grid, n_pmg=41, soc_range_pct=(45.0, 75.0))
    a = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, kernel="compiled", **kw)
    b = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, kernel="reference", **kw)
    assert a.objective_j == pytest.approx(b.objective_j, rel=1e-9)
    _same_cost_to_go(a, b, 1e-9)


def test_compiled_kernel_equals_reference_with_a_narrow_terminal_window(short):
    _, L = short
    kw = dict(soc_step_pct=0.5, soc_tol_pct=0.02, n_sub=32, soc_range_pct=(50, 70))
    a = solve_dp(L["p_trac_w"][:120], L["p_ac_w"][:120], PLANT, SOC0, **kw)
    b = solve_dp(L["p_trac_w"][:120], L["p_ac_w"][:120], PLANT, SOC0, kernel="reference", **kw)
    assert a.objective_j == pytest.approx(b.objective_j, rel=1e-9)


#: Stated error of the physical pack's compiled DP (lattice of pack currents plus the M/G-idle
#: control, cost expanded per 2.5-% block, the other columns' increments interpolated between 1-%
#: anchors) against the reference kernel on the control set the pack used before (201 P_M/G
#: levels, exact per-state increments).  Its optimum is lower (its control set holds the engine-
#: alone split at the M/G loss's no-load knee): on UDDS by 2.1e-4 / 2.2e-4 / 2.3e-4 at grids
#: 0.2 / 0.1 / 0.05 %, on the short cycle by 4.8e-5 at 0.2 % (benchmarks/dp.py, Dec 2026).
PHYSICAL_OPTIMUM_BELOW = 3e-4      # at most this much below the reference (relative)
PHYSICAL_OPTIMUM_ABOVE = 1e-5      # and at most this much above it
PHYSICAL_REPLAY_RTOL = 3e-4


@pytest.mark.parametrize("cycle,step", [("udds", 0.2), ("udds", 0.1), ("short", 0.2), ("short", 0.05)])
def test_physical_compiled_dp_against_the_reference_kernel(udds, short, cycle, step):
    plant = SC_PHYS.plant
    if cycle == "udds":
        L = udds["physical"]
    else:
        L = baseline_loads(short[0], SC_PHYS)
    a = solve_dp(L["p_trac_w"], L["p_ac_w"], plant, SOC0, soc_step_pct=step)
    b = solve_dp(L["p_trac_w"], L["p_ac_w"], plant, SOC0, soc_step_pct=step, control_grid="pmg")
    assert a.kernel == "compiled" and a.control_grid == "lattice" and b.kernel == "reference"
    rel = (a.objective_j - b.objective_j) / b.objective_j
    assert -PHYSICAL_OPTIMUM_BELOW <= rel <= PHYSICAL_OPTIMUM_ABOVE
    if cycle == "short":
        trace = short[0]
        ra = simulate(trace, ConstantSetpointAC.from_scenario(SC_PHYS), a.controller(), SC_PHYS).summary
        rb = simulate(trace, ConstantSetpointAC.from_scenario(SC_PHYS), b.controller(), SC_PHYS).summary
        assert ra["energy_equiv_mj"] == pytest.approx(rb["energy_equiv_mj"], rel=PHYSICAL_REPLAY_RTOL)
        assert abs(ra["soc_end_pct"] - SOC0) <= 0.1 + 1e-9
        # the replay reproduces the DP's value up to the interpolation of the cost-to-go
        assert ra["energy_equiv_mj"] * 1e6 == pytest.approx(a.objective_j, rel=3e-3)


def test_physical_cost_model_error_is_stated(short):
    """The per-block quadratic cost and the anchor interpolation against (nearly) exact versions."""
    L = baseline_loads(short[0], SC_PHYS)
    plant = SC_PHYS.plant
    a = solve_dp(L["p_trac_w"], L["p_ac_w"], plant, SOC0, soc_step_pct=0.2)
    with mock.patch.object(dp_module, "run_backward", partial(dp_kernels.run_backward, block_pct=1e-3, anchor_pct=0.1)):
        b = solve_dp(L["p_trac_w"], L["p_ac_w"], plant, SOC0, soc_step_pct=0.2)
    assert a.objective_j == pytest.approx(b.objective_j, rel=1e-6)
    assert a.objective_j != b.objective_j          # the patch took effect


def test_kernel_and_grid_combinations_are_checked(short):
    _, L = short
    with pytest.raises(ValueError, match="reference kernel"):
        solve_dp(L["p_trac_w"], L["p_ac_w"], SC_PHYS.plant, SOC0, kernel="reference")
    with pytest.raises(ValueError, match="control_grid='pmg' needs kernel='reference'"):
        solve_dp(L["p_trac_w"], L["p_ac_w"], SC_PHYS.plant, SOC0, kernel="compiled", control_grid="pmg")
    with pytest.raises(ValueError, match="kernel must be"):
        solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, kernel="numba")


def test_physical_lattice_minimum_equals_the_masked_formula():
    """The pack's lattice minimum (four levels a pass over each run's common levels, the rest state
    by state) against the plain formula, with ranges that move within a block and states without levels."""
    rng = np.random.default_rng(3)
    n_s, m, blk_w, tmin, n_t = 57, 4, 10, -7, 40
    n_blk = -(-n_s // blk_w)
    n_col = n_s + 20
    FR = rng.uniform(0.0, 10.0, m * n_col)
    FR[rng.random(FR.size) < 0.05] = np.inf
    C0, C1, C2 = (rng.normal(size=(n_blk, n_t)) for _ in range(3))
    s_i = rng.uniform(-1.0, 1.0, n_s)
    i0, i1, c_min = 3, 51, -1
    t_a = np.zeros(n_s + 2, np.int64)
    t_b = np.zeros(n_s + 2, np.int64)
    t_a[:i1 - i0 + 1] = tmin + rng.integers(0, 8, i1 - i0 + 1)
    t_b[:i1 - i0 + 1] = t_a[:i1 - i0 + 1] + rng.integers(-2, 30, i1 - i0 + 1)   # some ranges empty
    blk_lo = np.full(n_blk, tmin + n_t)
    blk_hi = np.full(n_blk, tmin - 1)
    for i in range(i0, i1 + 1):
        if t_b[i - i0] >= t_a[i - i0]:
            b = i // blk_w
            blk_lo[b], blk_hi[b] = min(blk_lo[b], t_a[i - i0]), max(blk_hi[b], t_b[i - i0])
    Jv0 = rng.uniform(5.0, 20.0, n_s)
    expect = Jv0.copy()
    for i in range(i0, i1 + 1):
        b, s = i // blk_w, s_i[i]
        for t in range(t_a[i - i0], t_b[i - i0] + 1):
            o, r = t // m, t % m
            v = C0[b, t - tmin] + s * (C1[b, t - tmin] + s * C2[b, t - tmin]) + FR[r * n_col + i + o - c_min]
            expect[i] = min(expect[i], v)
    Jv = Jv0.copy()
    dp_kernels._lattice_min_quadratic(Jv, i0, i1, blk_w, blk_lo, blk_hi, tmin, m, C0, C1, C2, s_i, t_a, t_b, FR,
                                      n_col, c_min)
    np.testing.assert_allclose(Jv, expect, rtol=1e-13)
    assert (Jv < Jv0).sum() > 20                         # the levels did lower the values


def test_physical_kernel_evaluates_the_generic_controls_beside_a_hole_in_the_next_cost_to_go(short):
    """A state the last step cannot continue from (an infinite next cost-to-go inside the finite range)
    changes the cost-to-go only of the states that can reach it: the generic controls (engine off, the
    engine-on range's ends, M/G idle) are still evaluated at every other state, exactly."""
    L = baseline_loads(short[0], SC_PHYS)
    runs = []

    def run_with(hole):
        def wrapped(xg, hi_r, tol, terminal, *args, **kwargs):
            J_n = np.array(terminal[0], float)
            if hole:
                finite = np.flatnonzero(np.isfinite(J_n))
                J_n[finite[finite.size // 2]] = np.inf
                runs.append((xg, finite[finite.size // 2]))
            out = dp_kernels.run_backward(xg, hi_r, tol, (J_n, *terminal[1:]), *args, **kwargs)
            runs.append(out[0][-2].copy())               # the last step's cost-to-go
            return out
        with mock.patch.object(dp_module, "run_backward", wrapped):
            solve_dp(L["p_trac_w"], L["p_ac_w"], SC_PHYS.plant, SOC0, soc_step_pct=0.2, terminal="cost",
                     soc_range_pct=(40, 80))

    run_with(False)
    run_with(True)
    J_plain, (xg, i_hole), J_hole = runs
    far = np.abs(xg - xg[i_hole]) > 3.0               # [%] of SOC: beyond any one-second increment
    assert np.isfinite(J_plain[far]).sum() > 50
    np.testing.assert_array_equal(J_hole[far], J_plain[far])
