"""The example model solves with the IPOPT bridge and agrees with the numeric plant."""

import pyomo.environ as pyo
import pytest

import hevptm.solvers  # noqa: F401  (registers hevptm_ipopt)
from hevptm.formulations import cabin as cab
from hevptm.formulations.example import build_example_model
from hevptm.formulations.scenario import load_scenario


def test_example_cooldown_solves_and_replays_on_the_plant():
    sc = load_scenario()
    c, t_amb, q_sol = sc.plant.cabin, sc.ambient.t_amb_c, sc.ambient.q_solar_w
    m = build_example_model(n=90, t_target_c=26.0, v_mps=10.0)
    res = pyo.SolverFactory("hevptm_ipopt").solve(m)
    assert res.solver.termination_condition == pyo.TerminationCondition.optimal
    b = m.cabin
    assert pyo.value(b.t_cab[90]) <= 26.0 + 1e-6
    # replay the optimal inputs through the same physics, numerically
    x = list(sc.initial.cabin.values())
    energy = 0.0
    for k in range(90):
        w, sp = pyo.value(b.w_bl[k]), pyo.value(b.t_evap_sp[k])
        energy += cab.ac_power_w(w, x[0], t_amb, x[3], 10.0, c)
        x = list(cab.cabin_step(*x, w, t_amb, q_sol, c)) + [cab.evap_step_c(x[3], sp, c)]
        assert x[0] == pytest.approx(pyo.value(b.t_cab[k + 1]), abs=1e-6)
    assert energy * 1e-3 == pytest.approx(pyo.value(m.energy), rel=1e-8)
    # optimal beats the full-blower, coldest-set-point policy that also reaches the target
    full = 0.0
    x = list(sc.initial.cabin.values())
    for k in range(90):
        full += cab.ac_power_w(c.w_bl_max_kgps, x[0], t_amb, x[3], 10.0, c)
        x = list(cab.cabin_step(*x, c.w_bl_max_kgps, t_amb, q_sol, c)) + [cab.evap_step_c(x[3], c.t_evap_sp_min_c, c)]
    assert x[0] <= 26.0 and energy < full
