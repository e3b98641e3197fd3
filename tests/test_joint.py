"""Joint co-optimization against the sequential chain: the study's outputs, the replay's
invariants, the decomposition, the corridor task, and bad inputs."""

import json
import re

import numpy as np
import pandas as pd
import pyomo.environ as pyo
import pytest

from hevptm.formulations import powertrain as pt
import hevptm.solvers.joint as sj
from hevptm.formulations.blocks.joint import build_joint_model, convex_mg_loss
from hevptm.formulations.blocks.longitudinal import check_task
from hevptm.formulations.params import ParameterError
from hevptm.formulations.scenario import load_scenario
from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.vehicle import step_kinematics
from hevptm.sim.replay import repair_and_replay
from hevptm.studies.cli import main
from hevptm.studies.joint import DRIVEN_NOTE, PLANNED_NOTE, corridor_case, cycle_case, drive, scenario_for

SC = load_scenario()
KEYS = ("sequential_energy_mj", "joint_energy_mj", "joint_relaxed_objective_mj", "sequential_gap_pct")


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("joint")
    rc = main(["joint", "--duration", "150", "--no-decomposition", "--out", str(out)])
    return rc, out, json.loads((out / "summary.json").read_text())


def test_joint_study_writes_its_results(study):
    rc, out, s = study
    assert rc == 0
    for f in ("summary.json", "comparison.md", "plan.csv", "joint_eq3.png", "joint_physical.png"):
        assert (out / f).exists() and (out / f).stat().st_size > 200
    assert set(s["batteries"]) == {"eq3", "physical"}
    for b, r in s["batteries"].items():
        for k in KEYS:
            assert np.isfinite(r[k])
        for case in ("sequential", "joint"):
            f = r[case]
            for k in ("soc_start_pct", "soc_end_pct", "ac_energy_mj", "mean_cabin_c", "energy_marginal_mj"):
                assert k in f
        assert r["sequential_gap_pct"] == pytest.approx(
            100 * (r["sequential_energy_mj"] - r["joint_energy_mj"]) / r["sequential_energy_mj"])
        assert r["joint_relaxation_is_bound"] is False
        assert r["joint_mg_loss"] == "none (Eq. 3)" if b == "eq3" else r["joint_mg_loss"].startswith(("convex", "exact"))
        assert (out / "cases" / b / "joint" / "timeseries.csv").exists()
    assert s["driven"] == PLANNED_NOTE   # a drive-cycle window: no traffic, the plans are scored
    md = (out / "comparison.md").read_text()
    assert "energy, trip's SOC value" in md and "rank (fixed / marginal)" in md


def test_joint_replay_is_feasible_comfortable_and_charge_sustaining(study):
    _, out, s = study
    for b, r in s["batteries"].items():
        for case in ("sequential", "joint"):
            f = r[case]
            assert f["feasible"] and f["soc_min_pct"] >= 25.0 and f["soc_max_pct"] <= 95.0
            assert abs(f["soc_end_pct"] - f["soc_start_pct"]) <= 0.1 + 1e-6
            assert f["distance_m"] == pytest.approx(s["task"]["distance_m"], rel=1e-6)
        assert r["joint"]["comfort_max_excess_c"] <= 0.05
        # comfort is matched: the joint's mean cabin temperature after the cool-down is not higher
        assert r["joint"]["mean_cabin_after_cooldown_c"] <= r["sequential"]["mean_cabin_after_cooldown_c"] + 0.01
        assert r["joint_replay_ok"]
    for b, r in s["batteries"].items():
        _assert_dominates(r)
    # the plan that was scored is the one written
    plan = pd.read_csv(out / "plan.csv")
    ts = pd.read_csv(out / "cases" / "physical" / "joint" / "timeseries.csv")
    np.testing.assert_allclose(ts["v_mps"], plan["v_joint_physical_mps"], atol=1e-5)


def _assert_dominates(r):
    """The returned joint plan is never beaten by the sequential chain, a decomposition or the coupled
    NLP's plan, all scored by the same plant replay; the refinement's accepted replays never rise."""
    rel = 1 + 1e-6
    assert r["joint_energy_mj"] <= r["sequential_energy_mj"] * rel
    assert r["joint_energy_mj"] <= r["coupled_energy_mj"] * rel
    if r["decomposition"]:
        assert r["joint_energy_mj"] <= r["decomposition_best_energy_mj"] * rel
        assert r["decomposition_best_energy_mj"] == min(d["energy_mj"] for d in r["decomposition"].values()
                                                        if d["admissible"])
    path = r["refinement"]["energy_path_mj"]
    assert len(path) >= 1 and all(b <= a for a, b in zip(path, path[1:]))
    assert r["planned"]["joint_energy_mj"] <= min(path) * rel
    assert r["planned"]["joint_energy_mj"] <= r["planned"]["sequential_energy_mj"] * rel
    assert r["joint_replay_ok"]
    co = r["coordinated"]
    if co is not None:
        # the coordinated plan is one of the joint procedure's candidates; as planned it never loses to the
        # sequential plan it starts from (the best replay seen is kept)
        assert r["joint_energy_mj"] <= co["energy_mj"] * rel and co["energy_mj"] == r["coordinated_energy_mj"]
        assert co["planned_energy_mj"] <= r["planned"]["sequential_energy_mj"] * rel
        assert co["rounds"] >= 1 and all(v > 0 for v in co["value_path_j_per_pct"] if v is not None)
        stages = [x["stage"] for x in co["stages"]]
        assert stages[0] == "sequential" and stages[1:3] == ["speed", "ac"]


def test_a_failed_refinement_round_ends_the_refinement_and_keeps_the_start(monkeypatch):
    """A fixed-mode NLP that does not converge is recorded as the last round; the start plan stays the result."""
    case = cycle_case("udds", 0, 40, SC.plant)
    scn = SC.updated(battery="eq3")
    sc, _, _ = scenario_for(case, scn, 0.1, None)
    v = case.reference["v_mps"].to_numpy()
    pol = {"v_mps": v, "w_bl_kgps": np.full(40, 0.08), "t_evap_sp_c": np.full(40, 8.0)}
    res, _ = repair_and_replay(v, pol["w_bl_kgps"], pol["t_evap_sp_c"], scn)

    def fail(*args, **kwargs):
        raise sj.JointSolveError("joint model (engine modes fixed): IPOPT returned Infeasible_Problem_Detected",
                                 status="Infeasible_Problem_Detected", iterations=7, build_s=0.1, solve_s=0.2)

    monkeypatch.setattr(sj, "solve_joint", fail)
    ref = sj.refine_fixed_modes(sc, scn.plant, pol, res, lambda p: pytest.fail("no plan to score"))
    assert ref.policy is pol and ref.replay is res and not ref.improved and ref.rounds == 1
    assert ref.energy_path_mj == [res.summary["energy_equiv_mj"]]
    assert "Infeasible_Problem_Detected" in ref.steps[-1]["status"] and not ref.steps[-1]["accepted"]
    assert ref.solve_s == pytest.approx(0.3)


def test_the_refinement_fixes_the_engine_modes_of_the_repair():
    """With the modes fixed the joint model's fuel is the exact fuel line: zero where the engine is off."""
    case = cycle_case("udds", 0, 40, SC.plant)
    scn = SC.updated(battery="physical")
    sc, _, _ = scenario_for(case, scn, 0.1, None)
    modes = np.zeros(40)
    modes[10:20] = 1.0
    m = build_joint_model(sc, scn.plant, mg_loss="exact", engine_modes=modes)
    assert all(m.split.u[k].fixed and m.split.u[k].value == modes[i] for i, k in enumerate(m.steps))
    k_on = list(m.steps)[12]
    m.split.p_eng[k_on].set_value(2e4)
    eng = scn.plant.engine
    assert pyo.value(m.split.fuel_w[k_on]) == pytest.approx(pt.engine_fuel_power_w(2e4, eng), rel=1e-12)
    with pytest.raises(ParameterError, match="engine_modes needs 40 values of 0 or 1"):
        build_joint_model(sc, scn.plant, engine_modes=np.full(40, 0.5))


def test_decomposition_freezes_each_coupling_and_the_joint_plan_dominates_it(tmp_path):
    rc = main(["joint", "--duration", "100", "--battery", "eq3", "--no-plot", "--out", str(tmp_path)])
    assert rc == 0
    r = json.loads((tmp_path / "summary.json").read_text())["batteries"]["eq3"]
    assert set(r["decomposition"]) == {"speed_ac", "ac_split", "speed_split", "all"}
    for cpl, d in r["decomposition"].items():
        assert d["feasible"] and d["terminal_soc_ok"]
        assert d["gap_lost_pct_points"] == pytest.approx(r["sequential_gap_pct"] - d["gap_pct"])
    _assert_dominates(r)
    # the refinement starts from the best of the candidates and, with the exact fuel line and battery and
    # the engine modes fixed, its NLP objective is close to its replay (the relaxation's is not)
    rf = r["refinement"]
    cands = {"sequential": r["sequential_energy_mj"], "coupled": r["coupled_energy_mj"],
             **{f"{c} frozen": d["energy_mj"] for c, d in r["decomposition"].items()}}
    assert rf["start"] in cands and cands[rf["start"]] == pytest.approx(min(cands.values()), rel=1e-12)
    assert rf["steps"][0]["energy_mj"] == pytest.approx(min(cands.values()), rel=1e-12)
    if rf["improved"]:
        assert r["joint_plan"] == "refined"
        assert abs(rf["final_mismatch_mj"]) < 0.25 * abs(r["joint_relaxation_mismatch_mj"])


def _synthetic_corridor():
    """A Stage I-like record without SUMO: an eco trace with absolute times and two crossings."""
    eco = stop_and_go_trace(n_stops=2, stop_s=10, cruise_s=30)
    eco["t_abs_s"] = eco["t_s"] + 500.0
    x = np.concatenate([[0.0], np.cumsum(step_kinematics(eco["v_mps"].to_numpy())[0])])
    crossings = []
    for name, frac in (("I1", 0.35), ("I2", 0.8)):
        t_c = float(np.interp(frac * x[-1], x, np.arange(x.size)))
        crossings.append({"run": "eco", "tls_id": name, "t_cross_s": 500.0 + t_c, "window_start_s": 500.0 + t_c - 4.0,
                          "window_end_s": 500.0 + t_c + 20.0})
    crossings.append({"run": "baseline", "tls_id": "I1", "t_cross_s": 530.0, "window_start_s": np.nan,
                      "window_end_s": np.nan})
    return eco.copy(), eco, {"crossings": crossings}


def test_corridor_task_uses_stage1_windows_and_the_trace_meets_it():
    case = corridor_case(traces=_synthetic_corridor())
    t = case.task
    assert len(t.arrivals) == 2 and [a.name for a in t.arrivals] == ["I1", "I2"]
    v = case.reference["v_mps"].to_numpy()
    x = np.concatenate([[0.0], np.cumsum(step_kinematics(v)[0])])
    check_task(t)
    for a in t.arrivals:
        t_pass = float(np.interp(a.position_m, x, np.arange(x.size)))
        assert a.t_open_s - 1e-6 <= t_pass <= a.t_close_s + 1e-6
    assert t.distance_m == pytest.approx(x[-1]) and t.duration_s == len(v)
    # the first seconds of the trip: the stop bars crossed in them, the distance of the window
    part = corridor_case(traces=_synthetic_corridor(), duration_s=60)
    assert part.task.duration_s == 60 and [a.name for a in part.task.arrivals] == ["I1"]
    assert part.task.distance_m == pytest.approx(float(np.sum(step_kinematics(v[:60])[0])))
    check_task(part.task)


def test_a_cycle_window_is_scored_as_planned():
    case = cycle_case("udds", 0, 60, SC.plant)
    v = case.reference["v_mps"].to_numpy()
    d = drive(v, case)
    assert d.drive is None and d.departure == {} and np.array_equal(d.v_mps, v)


@pytest.fixture(scope="module")
def corridor_study(tmp_path_factory):
    out = tmp_path_factory.mktemp("joint_corridor")
    rc = main(["joint", "--source", "corridor", "--release", "120", "--duration", "120", "--no-decomposition",
               "--no-coordinated", "--no-plot", "--out", str(out)])
    return rc, out, json.loads((out / "summary.json").read_text())


def test_corridor_plans_are_driven_through_sumo_and_the_as_driven_traces_scored(corridor_study):
    """Both sides' plans go through SUMO in the same traffic; the scored traces are the as-driven ones."""
    rc, out, s = corridor_study
    assert rc == 0 and s["driven"] == DRIVEN_NOTE
    # sequential, the follower check, and per battery the coupled NLP's plan and the refined one
    assert s["drive"]["sumo_runs"] == 2 + sum(1 + r["refinement"]["improved"] for r in s["batteries"].values())
    # the follower alone departs little from a plan the traffic allowed (the eco controller's own drive)
    chk = s["drive"]["follower_check"]
    assert chk["rms_speed_diff_mps"] < 0.2 and chk["max_abs_arrival_delay_s"] < 0.5 and chk["start_offset_s"] == 0
    for b, r in s["batteries"].items():
        assert set(r["departure"]) == {"sequential", "joint"}
        for side in ("sequential", "joint"):
            dep = r["departure"][side]
            assert dep["red_crossings"] == 0 and dep["start_offset_s"] == 0
            assert [x["tls_id"] for x in dep["stop_bars"]] == [w["name"] for w in s["task"]["windows"]]
            assert np.isfinite(dep["rms_speed_diff_mps"]) and dep["override_s"] >= 0.0
            # the scored trace is the as-driven one, not the plan
            ts = pd.read_csv(out / "cases" / b / side / "timeseries.csv")
            tr = pd.read_csv(out / "driven" / f"{'sequential' if side == 'sequential' else 'joint_' + b}_trace.csv")
            np.testing.assert_allclose(ts["v_mps"], tr["v_mps"], atol=1e-5)
            assert r[side]["distance_m"] == pytest.approx(dep["distance_driven_m"], rel=1e-4)
            # the same windows, comfort band, start and terminal SOC on both sides, as driven
            f = r[side]
            assert f["feasible"] and abs(f["soc_end_pct"] - f["soc_start_pct"]) <= 0.1 + 1e-6
            assert f["comfort_max_excess_c"] <= 0.05
        assert r["sequential_gap_pct"] == pytest.approx(
            100 * (r["sequential_energy_mj"] - r["joint_energy_mj"]) / r["sequential_energy_mj"])
        _assert_dominates(r)
    md = (out / "comparison.md").read_text()
    assert "How far the as-driven traces depart from the plans" in md and "as planned" in md


@pytest.mark.parametrize("extra, message", [
    (["--windows", "WINDOWS"], "green window W1: the stop bar at 300.0 m cannot be reached by the window's close"),
    (["--cooldown-rate", "0.5"], "comfort band unreachable: T_UL"),
    (["--soc-window", "59.95", "60.05"], r"SOC window \[59.95, 60.05\] % cannot be held|SOC (lower|upper) limit"),
    (["--start", "5000"], "start = 5000"),
    (["--t-ul", "35"], r"--t-ul 35: comfort.t_ul_c = 35(\.0)? °C is outside the allowed range \[26(\.0)?, 31(\.0)?\] °C"),
    (["--t-ul", "20"], r"--t-ul 20: comfort.t_ll_c = 22(\.0)? °C must be below comfort.t_ul_c"),
    (["--soc-window", "59.95", "60.05", "--battery", "physical"], r"SOC window \[59.95, 60.05\] % cannot be held"),
    (["--soc-window", "70", "80"], r"initial_state.soc_pct = 60(\.0)? % is outside the allowed range \[70(\.0)?, 80(\.0)?\]"),
])
def test_bad_input_gets_a_clear_error_and_writes_nothing(tmp_path, capsys, extra, message):
    wfile = tmp_path / "w.csv"
    pd.DataFrame({"position_m": [300.0], "t_open_s": [0.0], "t_close_s": [5.0]}).to_csv(wfile, index=False)
    extra = [str(wfile) if e == "WINDOWS" else e for e in extra]
    out = tmp_path / "out"
    rc = main(["joint", "--duration", "120", "--battery", "eq3", "--no-decomposition", "--out", str(out)] + extra)
    err = capsys.readouterr().err
    assert rc == 2
    assert "error" in err and "Traceback" not in err
    assert re.search(message, err), err
    assert not out.exists() or not any(out.iterdir())


def test_the_convex_mg_loss_is_the_envelope_of_the_exact_one_and_the_replay_keeps_the_exact_loss():
    """The physical battery's M/G loss in the joint model: an under-estimate, equal at zero and full power,
    convex; the model is built with it by default, with the exact loss on request, never with Eq. (3)."""
    mot = SC.plant.motor
    env = convex_mg_loss(mot)
    p = np.linspace(-mot.p_regen_max_w, mot.p_max_w, 4001)
    exact, lo = pt.motor_loss_w(p, mot), pt.motor_loss_w(p, env)
    assert (lo <= exact + 1e-9).all() and (exact - lo).max() > 100.0   # a strict under-estimate in between
    assert lo[np.argmin(abs(p))] == pytest.approx(0.0, abs=1e-9)
    top = max(mot.p_max_w, mot.p_regen_max_w)
    assert pt.motor_loss_w(top, env) == pytest.approx(pt.motor_loss_w(top, mot), rel=1e-9)
    assert (np.diff(lo, 2) >= -1e-9).all() and (np.diff(exact, 2) < -1e-6).any()   # convex; the exact is not
    assert (env.p_max_w, env.p_regen_max_w, env.loss_c2_per_w) == (mot.p_max_w, mot.p_regen_max_w, mot.loss_c2_per_w)
    # the model sees the form it is asked for
    case = cycle_case("udds", 0, 40, SC.plant)
    for b, forms in (("physical", {"convex": "convex", "exact": "exact"}), ("eq3", {"convex": "none (Eq. 3)"})):
        scn = SC.updated(battery=b)
        plant = scn.plant
        sc, _, _ = scenario_for(case, scn, 0.1, None)
        body = {}
        for form, seen in forms.items():
            m = build_joint_model(sc, plant, mg_loss=form)
            assert m.mg_loss == seen
            k = list(m.steps)[5]
            body[form] = []
            for p_mg in (0.0, 5e3):   # the SOC step at the same point, M/G idle and at 5 kW
                m.split.p_mg[k].set_value(p_mg)
                body[form].append(pyo.value(m.split.soc_dyn[k].body))
        if b == "physical":
            assert body["convex"][0] == pytest.approx(body["exact"][0], abs=1e-9)
            # 5 kW: the envelope loses less, so the model's SOC step soc[k+1] - soc[k] - Δsoc is smaller
            # (Δsoc falls less) than with the exact loss
            assert body["convex"][1] < body["exact"][1] - 1e-3
    with pytest.raises(ParameterError, match="mg_loss = 'linear'; allowed"):
        build_joint_model(sc, plant, mg_loss="linear")


def test_the_exact_mg_loss_is_solved_when_the_envelope_does_not_converge(monkeypatch):
    """A convex-envelope solve that stops at its iteration cap falls back to the exact loss, says so,
    and counts the failed attempt's time."""
    case = cycle_case("udds", 0, 40, SC.plant)
    scn = SC.updated(battery="physical")
    plant = scn.plant
    sc, _, _ = scenario_for(case, scn, 0.1, None)
    warm = {"v_mps": case.reference["v_mps"].to_numpy()}
    ok = sj.solve_joint(sc, plant, warm=warm)
    assert ok.info["mg_loss"] == "convex" and "convex_attempt_s" not in ok.info
    monkeypatch.setattr(sj, "CONVEX_MAX_ITER", 1)
    fb = sj.solve_joint(sc, plant, warm=warm)
    assert fb.info["mg_loss"].startswith("exact (the convex envelope did not converge: IPOPT returned")
    assert fb.info["convex_attempt_iterations"] == 1 and 0.0 < fb.info["convex_attempt_s"] < fb.build_s + fb.solve_s
    ex = sj.solve_joint(sc, plant, warm=warm, mg_loss="exact")
    assert ex.info["mg_loss"] == "exact"
    np.testing.assert_allclose(fb.policy["v_mps"], ex.policy["v_mps"], atol=1e-6)   # the same exact solve
