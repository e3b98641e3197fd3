"""Plant bookkeeping: energy conserved at every step, the SOC window enforced, the rule-based split
keeps SOC in its window (a 2-hour idle with the A/C on at 35 °C included)."""

import numpy as np
import pandas as pd
import pytest

from hevptm.formulations import powertrain as pt
from hevptm.formulations import vehicle as veh
from hevptm.formulations.battery import SocWindowError, battery_model
from hevptm.formulations.cycles import load_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.sim.simulate import InfeasibleDemandError, simulate
from hevptm.studies.ranking import marginal_figures, rank_runs

SC = load_scenario()
PLANT = SC.plant


def _ac(sc=SC):
    return ConstantSetpointAC.from_scenario(sc)


def _rule(sc=SC):
    return RuleBasedSplit.from_scenario(sc)


def random_trace(rng, n=400):
    """A random urban/suburban speed trace: stops, launches, cruising, hard braking (1 s)."""
    v, out = 0.0, []
    while len(out) < n:
        mode = rng.integers(4)
        dur = int(rng.integers(5, 40))
        for _ in range(dur):
            if mode == 0:
                v = 0.0
            elif mode == 1:  # launches up to what engine + motor can deliver (~55 kW at the wheels)
                v = min(v + min(rng.uniform(0.3, 2.5), 55e3 / (1700.0 * max(v, 5.0))), 33.0)
            elif mode == 2:
                v = max(v - rng.uniform(0.5, 4.0), 0.0)
            else:
                v = float(np.clip(v + min(rng.normal(0, 0.4), 0.5), 0.0, 33.0))
            out.append(v)
    return pd.DataFrame({"t_s": np.arange(n, dtype=float), "v_mps": np.asarray(out[:n])})


class RandomSplit:
    """Random engine commands (off, below the minimum, in range, far above), to hit every branch of
    the plant's projection onto the admissible split."""

    name = "random"

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)

    def reset(self, plant, soc_pct):
        pass

    def act(self, k, obs):
        r = self.rng.integers(4)
        return [0.0, 1000.0, float(self.rng.uniform(3e3, 71e3)), 2e5][r]


def _check_conservation(ts, plant):
    p_wheel, loss = ts["p_wheel_w"].to_numpy(), ts["p_driveline_loss_w"].to_numpy()
    p_eng, p_mg, p_brake = ts["p_eng_w"].to_numpy(), ts["p_mg_w"].to_numpy(), ts["p_brake_w"].to_numpy()
    # wheel power + driveline loss = engine + M/G + friction brakes, every step
    np.testing.assert_allclose(p_wheel + loss, p_eng + p_mg + p_brake, atol=1e-6)
    assert np.all(p_brake <= 1e-9), f"friction brake adds energy: max {p_brake.max()} W"
    assert np.all(loss >= -1e-9)
    # the driveline loss is the one of the road-load physics
    demand = veh.traction_power_w(p_wheel, plant.vehicle)
    np.testing.assert_allclose(loss, demand - p_wheel, atol=1e-6)
    lo, hi = pt.mg_power_bounds_w(ts["p_ac_w"].to_numpy(), plant.motor, plant.battery)
    assert np.all(p_mg >= lo - 1e-6) and np.all(p_mg <= hi + 1e-6)
    on = p_eng > 0
    assert np.all(p_eng[on] >= plant.engine.p_min_on_w - 1e-9) and np.all(p_eng <= plant.engine.p_max_w + 1e-9)
    # friction braking only where the M/G is at its charging limit or the demand exceeds regen
    extra = p_brake < -1e-6
    assert np.all((p_mg[extra] <= lo[extra] + 1e-6) | (p_eng[extra] == 0))


@pytest.mark.parametrize("seed", range(12))
def test_energy_conserved_every_step_random_traces(seed):
    rng = np.random.default_rng(seed)
    trace = random_trace(rng)
    split = _rule() if seed % 2 else RandomSplit(seed)
    res = simulate(trace, _ac(), split, SC, soc_window="flag")
    _check_conservation(res.timeseries, PLANT)
    s = res.summary
    assert s["friction_brake_mj"] >= 0.0
    assert s["soc_min_pct"] <= s["soc_end_pct"] <= s["soc_max_pct"]


def test_regression_t115_udds_no_negative_braking():
    # UDDS t = 115 s: the engine was on while braking beyond the charging limit; the plant used to
    # book the gap as +518 W of "braking"
    res = simulate(load_trace("udds"), _ac(), _rule(), SC)
    _check_conservation(res.timeseries, PLANT)
    assert res.timeseries["p_brake_w"].max() <= 0.0
    assert res.summary["friction_brake_mj"] >= 0.0


def test_apply_split_branches():
    p = PLANT
    lo, hi = pt.mg_power_bounds_w(1500.0, p.motor, p.battery)
    # braking beyond the charging limit with the engine commanded on: engine off, brakes take the rest
    pe, pm, pb = pt.apply_split(0, 0.0, lo - 5000.0, 1500.0, 20e3, p)
    assert pe == 0.0 and pm == pytest.approx(lo) and pb == pytest.approx(-5000.0)
    # braking within the charging limit, engine commanded on but its minimum would overcharge: off
    pe, pm, pb = pt.apply_split(0, 0.0, lo + 500.0, 1500.0, 10e3, p)
    assert pe == 0.0 and pm == pytest.approx(lo + 500.0) and pb == 0.0
    # demand above the electric limit with the engine off: the engine starts at the least power
    pe, pm, pb = pt.apply_split(0, 0.0, hi + 10e3, 1500.0, 0.0, p)
    assert pe == pytest.approx(max(10e3, p.engine.p_min_on_w)) and pm == pytest.approx(hi) and pb == 0.0
    with pytest.raises(InfeasibleDemandError, match="exceeds engine max"):
        pt.apply_split(3, 3.0, hi + p.engine.p_max_w + 1.0, 1500.0, 50e3, p)


@pytest.mark.parametrize("battery", ["eq3", "physical"])
def test_two_hour_idle_with_ac_keeps_soc_in_window(battery):
    sc = SC.updated(battery=battery, t_amb_c=35.0, q_solar_w=800.0)
    plant = sc.plant
    idle = pd.DataFrame({"t_s": np.arange(7200.0), "v_mps": np.zeros(7200)})
    res = simulate(idle, _ac(sc), _rule(sc), sc)
    s = res.summary
    b = plant.battery
    assert s["feasible"] and b.soc_min_pct <= s["soc_min_pct"] and s["soc_max_pct"] <= b.soc_max_pct
    # it charges with the engine at standstill, as the real car does
    assert s["fuel_g"] > 0 and s["engine_starts"] >= 1
    assert res.timeseries["p_mg_w"].min() < -1000.0
    # and still leaves the short urban stops electric (the band is wide)
    assert s["soc_min_pct"] > 40.0


def _always_off():
    class Off:
        name = "off"

        def reset(self, plant, soc):
            pass

        def act(self, k, obs):
            return 0.0
    return Off()


def test_leaving_the_soc_window_is_refused_or_flagged():
    trace = load_trace("udds")
    with pytest.raises(SocWindowError, match=r"SOC window left at t = \d+ s \(step \d+\): SOC \d+\.\d+ % is below "
                                             r"battery.soc_min_pct = 25 %"):
        simulate(trace, _ac(), _always_off(), SC)
    res = simulate(trace, _ac(), _always_off(), SC, soc_window="flag")
    s = res.summary
    assert not s["feasible"] and not s["soc_window_ok"]
    assert s["soc_window_violation"]["limit"] == "soc_min_pct" and s["soc_min_pct"] < 25.0
    with pytest.raises(ValueError, match="soc_window"):
        simulate(trace, _ac(), _always_off(), SC, soc_window="ignore")


def test_summary_reports_soc_extremes_and_eq3_domain():
    res = simulate(load_trace("hwfet"), _ac(), _rule(), SC)
    s, ts = res.summary, res.timeseries
    assert s["soc_min_pct"] == pytest.approx(min(ts["soc_pct"].min(), s["soc_end_pct"]))
    assert s["soc_max_pct"] == pytest.approx(max(ts["soc_pct"].max(), s["soc_end_pct"]))
    assert s["battery"] == "eq3" and s["feasible"]
    # the A/C cool-down draws more than Eq. (3)'s trusted A/C range
    p_max = battery_model(PLANT).p_ac_max_w
    assert s["eq3_out_of_domain_s"] == int((ts["p_ac_w"] > p_max + 1.0).sum()) > 0


def test_fair_ranking_flags_flips_and_skips_infeasible_runs():
    # run B ends 1 % lower: the fixed factor (22.4 kJ x 3.10 per %) charges 69 kJ, the trip's value
    # (90 kJ per %) charges more, and B's apparent lead is gone
    a = {"fuel_mj": 10.00, "soc_start_pct": 60.0, "soc_end_pct": 60.0}
    b = {"fuel_mj": 9.92, "soc_start_pct": 60.0, "soc_end_pct": 59.0}
    fa, fb = marginal_figures(a, 90e3), marginal_figures(b, 90e3)
    assert fb["energy_marginal_mj"] == pytest.approx(9.92 + 0.09)
    e_fixed = lambda s: s["fuel_mj"] + (s["soc_start_pct"] - s["soc_end_pct"]) * PLANT.battery.energy_per_pct_j * 3.0960 / 1e6
    t = pd.DataFrame([dict(case="A", energy_equiv_mj=e_fixed(a), feasible=True, **a, **fa),
                      dict(case="B", energy_equiv_mj=e_fixed(b), feasible=True, **b, **fb),
                      dict(case="C", energy_equiv_mj=1.0, energy_marginal_mj=1.0, fuel_mj=1.0, soc_start_pct=60.0,
                           soc_end_pct=20.0, feasible=False)])
    r = rank_runs(t).set_index("case")
    assert r.loc["B", "rank_fixed"] == 1 and r.loc["B", "rank_marginal"] == 2 and r.loc["B", "rank_flip"]
    assert r.loc["A", "same_soc"] and not r.loc["B", "same_soc"]
    assert np.isnan(r.loc["C", "rank_fixed"]) and not r.loc["C", "rank_flip"]   # infeasible: never ranked
