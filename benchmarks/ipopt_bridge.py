"""Benchmark of the IPOPT bridge on an A/C-scheduling-shaped MPC NLP (prints figures only).

The NLP is the long-horizon A/C scheduling problem's shape (paper Eq. (5)): 180 one-second steps
of the 4-state cabin model of :mod:`hevptm.formulations.cabin` (cabin air, interior, shell,
evaporator wall), two inputs (blower flow, evaporator set-point) and one comfort slack per step,
nonlinear dynamics (products of blower flow and temperatures, ``exp`` in the evaporator
effectiveness), the A/C power with its division by the COP's ``(T_amb + ΔT_c - T_evap)`` and by
``η_AC(V)``, bounds, and a quadratic set-point term.  The initial state and the speed preview are
variables with equal bounds, so a receding-horizon step only changes bounds.

For each back-end it prints medians over repeated runs of: Pyomo build, NL write, derivative
set-up (NL import, SX expansion and differentiation, back-end set-up), the first (cold) solve of
the persistent plugin, the warm re-solve after changing the initial state, iterations, and a
one-off ``SolverFactory("hevptm_ipopt").solve(model)`` (compile, solve and load through Pyomo's
solver machinery), and the same one-off solve and warm re-solve through Pyomo's new solver
interface (``pyomo.contrib.solver``'s ``SolverFactory("hevptm_ipopt")`` and
``("hevptm_ipopt_persistent")``, :mod:`hevptm.solvers.ipopt_contrib`).  Then the ratios: the bridge's cold solve to CasADi's own ``nlpsol`` on the
same expressions, timed right next to it in every repetition (median of the per-repetition
ratios; target <= 1.2, casadi back-end), the share of the solve spent in callbacks (target
<= 25 %, cyipopt back-end), warm re-solve / (first build + solve) (target <= 0.3), and the new
interface's one-off solve and warm re-solve to the legacy plugin's on the same model (timed next to
each other, alternating order; medians of the per-repetition ratios).

Run: ``python benchmarks/ipopt_bridge.py [--repeats N]``.
"""

from __future__ import annotations

import argparse
import statistics
import time

import casadi as ca
import numpy as np
import pyomo.environ as pyo
from pyomo.contrib.solver.common.factory import SolverFactory as ContribSolverFactory
from pyomo.contrib.solver.common.results import TerminationCondition as ContribTermination

from hevptm.formulations import cabin
from hevptm.formulations.scenario import load_scenario
from hevptm.solvers.ipopt_bridge import BACKENDS, PersistentIpopt

HORIZON = 180  # steps of 1 s (paper: H_l = 180 s)
T_SET_C = 26.0  # cabin set-point [°C]
SLACK_MAX_K = 1.0  # the set-point may rise by up to 1 K (paper §IV-B)
W_SETPOINT = 50.0  # weight of the squared set-point deviation [W/K²]
W_SLACK = 200.0  # weight of the squared slack [W/K²]
IPOPT_OPTIONS = {"tol": 1e-8}


def speed_preview_mps(n: int) -> np.ndarray:
    """Stop-and-go speed preview [m/s]: cruise, brake to a red light, wait, accelerate."""
    t = np.arange(n)
    return np.clip(12.0 * (1 + np.cos(2 * np.pi * t / 120.0)) / 2 + 2.0 * np.sin(t / 7.0), 0.0, None)


def build_mpc(p: cabin.CabinParams, amb, x0_c) -> pyo.ConcreteModel:
    """A/C scheduling MPC over :data:`HORIZON` steps built from the cabin model's equations
    (``amb``: the scenario's ambient, ``x0_c``: the initial cabin states [°C])."""
    m = pyo.ConcreteModel(name="ac_scheduling_mpc")
    m.k = pyo.RangeSet(0, HORIZON)
    m.ku = pyo.RangeSet(0, HORIZON - 1)
    m.t_cab = pyo.Var(m.k, bounds=(10.0, 45.0), initialize=x0_c[0])
    m.t_int = pyo.Var(m.k, bounds=(10.0, 50.0), initialize=x0_c[1])
    m.t_sh = pyo.Var(m.k, bounds=(10.0, 60.0), initialize=x0_c[2])
    m.t_ev = pyo.Var(m.k, bounds=(p.t_evap_min_c, p.t_evap_max_c), initialize=x0_c[3])
    m.w_bl = pyo.Var(m.ku, bounds=(p.w_bl_min_kgps, p.w_bl_max_kgps), initialize=0.1)
    m.t_sp = pyo.Var(m.ku, bounds=(p.t_evap_sp_min_c, p.t_evap_sp_max_c), initialize=6.0)
    m.eps = pyo.Var(m.ku, bounds=(0.0, SLACK_MAX_K), initialize=0.5)
    m.v = pyo.Var(m.ku, initialize=0.0)  # speed preview: "parameter variables" (lb == ub)
    for k, v in zip(m.ku, speed_preview_mps(HORIZON)):
        m.v[k].setlb(float(v))
        m.v[k].setub(float(v))
    set_initial_state(m, x0_c)

    def dynamics(m, k):
        t_cab, t_int, t_sh = cabin.cabin_step(m.t_cab[k], m.t_int[k], m.t_sh[k], m.t_ev[k], m.w_bl[k],
                                              amb.t_amb_c, amb.q_solar_w, p)
        return [m.t_cab[k + 1] == t_cab, m.t_int[k + 1] == t_int, m.t_sh[k + 1] == t_sh,
                m.t_ev[k + 1] == cabin.evap_step_c(m.t_ev[k], m.t_sp[k], p)]

    m.dyn = pyo.ConstraintList()
    for k in m.ku:
        for con in dynamics(m, k):
            m.dyn.add(con)
    m.obj = pyo.Objective(expr=sum(
        cabin.ac_power_w(m.w_bl[k], m.t_cab[k], amb.t_amb_c, m.t_ev[k], m.v[k], p)
        + W_SETPOINT * (m.t_cab[k + 1] - T_SET_C - m.eps[k]) ** 2 + W_SLACK * m.eps[k] ** 2
        for k in m.ku) / HORIZON)
    return m


def set_initial_state(m, x0_c) -> None:
    """Set the initial-state "parameter variables" (lb == ub) of the MPC."""
    for var, value in zip((m.t_cab[0], m.t_int[0], m.t_sh[0], m.t_ev[0]), x0_c):
        var.setlb(value)
        var.setub(value)


def _direct_nlpsol(nlp):
    """CasADi's own ``nlpsol`` (it derives its own derivatives) on the compiled expressions."""
    return ca.nlpsol("direct", "ipopt", {"x": nlp.x, "f": nlp.f, "g": nlp.g},
                     {"print_time": False, "ipopt": {"sb": "yes", "print_level": 0, **IPOPT_OPTIONS}})


def run_backend(sc, backend: str, repeats: int) -> dict[str, list[float]]:
    """Timings [s], iterations and ratios of ``repeats`` build/compile/solve/re-solve cycles.

    Each cycle also times CasADi's own ``nlpsol`` on the same NLP, bounds, starting point (the
    model's initial values) and IPOPT options, right before or after (alternating) the bridge's
    first solve, and a one-off ``SolverFactory("hevptm_ipopt")`` solve of a fresh model.
    """
    rows: dict[str, list[float]] = {}

    def record(**values):
        for key, value in values.items():
            rows.setdefault(key, []).append(value)

    p, amb = sc.plant.cabin, sc.ambient
    x0 = tuple(sc.initial.cabin.values())
    for rep in range(repeats):
        t0 = time.perf_counter()
        model = build_mpc(p, amb, x0)
        t_build = time.perf_counter() - t0
        opt = PersistentIpopt(model, backend=backend, options=IPOPT_OPTIONS)
        nlp = opt.compiled
        direct = _direct_nlpsol(nlp)
        lbx, ubx = nlp.variable_bounds()
        start = np.clip(nlp.initial_point(), lbx, ubx)

        def time_direct():
            t = time.perf_counter()
            direct(x0=start, lbx=lbx, ubx=ubx, lbg=nlp.g_lb, ubg=nlp.g_ub)
            assert direct.stats()["success"]
            return time.perf_counter() - t

        direct_s = time_direct() if rep % 2 == 0 else None
        first = opt.solve()
        if direct_s is None:
            direct_s = time_direct()
        assert first.solver.termination_condition == pyo.TerminationCondition.optimal
        set_initial_state(model, (x0[0] - 0.3, x0[1] - 0.05, x0[2] - 0.1, x0[3] - 0.5))
        warm = opt.solve()
        assert warm.solver.termination_condition == pyo.TerminationCondition.optimal
        def time_legacy_one_off():
            fresh = build_mpc(p, amb, x0)
            t = time.perf_counter()
            res = pyo.SolverFactory("hevptm_ipopt", backend=backend).solve(fresh, options=IPOPT_OPTIONS)
            assert res.solver.termination_condition == pyo.TerminationCondition.optimal
            return time.perf_counter() - t

        def time_contrib_one_off():
            fresh = build_mpc(p, amb, x0)
            t = time.perf_counter()
            res = ContribSolverFactory("hevptm_ipopt", backend=backend).solve(
                fresh, solver_options=IPOPT_OPTIONS)
            assert res.termination_condition == ContribTermination.convergenceCriteriaSatisfied
            return time.perf_counter() - t

        if rep % 2 == 0:
            one_off_s, contrib_s = time_legacy_one_off(), time_contrib_one_off()
        else:
            contrib_s, one_off_s = time_contrib_one_off(), time_legacy_one_off()
        contrib_model = build_mpc(p, amb, x0)
        contrib_opt = ContribSolverFactory("hevptm_ipopt_persistent", backend=backend,
                                           solver_options=IPOPT_OPTIONS)
        contrib_opt.solve(contrib_model)
        set_initial_state(contrib_model, (x0[0] - 0.3, x0[1] - 0.05, x0[2] - 0.1, x0[3] - 0.5))
        contrib_warm = contrib_opt.solve(contrib_model)
        assert contrib_warm.termination_condition == ContribTermination.convergenceCriteriaSatisfied
        record(build=t_build, nl_write=nlp.timings["nl_write_s"], nl_import=nlp.timings["nl_import_s"],
               derivatives=nlp.timings["derivatives_s"],
               backend_setup=opt.setup_time_s - sum(nlp.timings.values()),
               first_solve=first.solver.wallclock_time, first_iter=first.solver.iterations,
               warm_solve=warm.solver.wallclock_time, warm_iter=warm.solver.iterations,
               one_off=one_off_s, direct=direct_s, contrib_one_off=contrib_s,
               contrib_warm=contrib_warm.timing_info.wall_time,
               contrib_warm_iter=contrib_warm.extra_info.iteration_count,
               contrib_ratio=contrib_s / one_off_s,
               contrib_warm_ratio=contrib_warm.timing_info.wall_time / warm.solver.wallclock_time,
               direct_ratio=first.solver.wallclock_time / direct_s,
               callback_share=first.solver.callback_time / first.solver.ipopt_time,
               warm_ratio=warm.solver.wallclock_time
               / (t_build + opt.setup_time_s + first.solver.wallclock_time),
               n=nlp.n, m=nlp.m)
    return rows


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7, help="repetitions per figure (median)")
    args = parser.parse_args(argv)
    sc = load_scenario()
    med = statistics.median
    results = {backend: run_backend(sc, backend, args.repeats) for backend in BACKENDS}
    first = results[BACKENDS[0]]
    print(f"A/C scheduling MPC: horizon {HORIZON} steps, {first['n'][0]} variables, "
          f"{first['m'][0]} constraints; medians of {args.repeats} runs, times in ms")
    labels = [("build", "Pyomo build"), ("nl_write", "NL write"), ("nl_import", "NL import (CasADi)"),
              ("derivatives", "SX expand + derivatives"), ("backend_setup", "back-end set-up"),
              ("first_solve", "first solve (cold)"), ("warm_solve", "warm re-solve, new x0"),
              ("one_off", "one-off SolverFactory solve"),
              ("contrib_one_off", "one-off, new interface (contrib)"),
              ("contrib_warm", "warm re-solve, new interface"),
              ("direct", "direct casadi nlpsol, same NLP")]
    print(f"{'':38s}" + "".join(f"{b:>12s}" for b in BACKENDS))
    for key, label in labels:
        print(f"{label:38s}" + "".join(f"{1e3 * med(results[b][key]):12.1f}" for b in BACKENDS))
    for key, label in (("first_iter", "iterations, first solve"), ("warm_iter", "iterations, warm re-solve"),
                       ("contrib_warm_iter", "iterations, warm re-solve, new interface")):
        print(f"{label:38s}" + "".join(f"{med(results[b][key]):12.0f}" for b in BACKENDS))
    print()
    for b in BACKENDS:
        print(f"[{b}] bridge first solve / direct nlpsol     = {med(results[b]['direct_ratio']):5.2f}"
              + ("   (target <= 1.2)" if b == "casadi" else ""))
    for b in BACKENDS:
        print(f"[{b}] function-evaluation share of solve     = {100 * med(results[b]['callback_share']):5.1f} %"
              + ("   (target <= 25 %, Python callbacks)" if b == "cyipopt" else ""))
    for b in BACKENDS:
        print(f"[{b}] warm re-solve / (build + set-up + solve) = {med(results[b]['warm_ratio']):5.2f}"
              "   (target <= 0.3)")
    for b in BACKENDS:
        print(f"[{b}] new interface / legacy plugin, one-off   = {med(results[b]['contrib_ratio']):5.2f}")
    for b in BACKENDS:
        print(f"[{b}] new interface / legacy, warm re-solve    = {med(results[b]['contrib_warm_ratio']):5.2f}")


if __name__ == "__main__":
    main()
