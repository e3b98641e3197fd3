"""Plan follower: a fixed speed plan commanded like the eco controller's, on a stand-in road and in SUMO."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from hevptm.formulations.blocks.longitudinal import Arrival
from hevptm.formulations.speed_profile import DrivingLimits
from hevptm.control.ecodrive import load_ecodrive_params
from hevptm.sim.plan_follow import (PlanDrive, PlanFollower, SpeedPlanTrace, drive_plan, load_plan_follow_params,
                                        plan_departure)
from hevptm.sim.sumo import EcoState
from hevptm.studies.corridor import CorridorConfig, load_settings, simulate_batch, trace_1s

V_LIM = 17.88


class Road:
    """A straight road; the vehicle follows the command within SUMO-like limits and never closes on
    an optional leader that drives at ``lead_v`` until ``lead_until_s`` and then leaves."""

    step_s = 0.1

    def __init__(self, lead_gap_m=None, lead_v=5.0, lead_until_s=math.inf):
        self.x = self.t = 0.0
        self.v, self.cmd = 10.0, None
        self.lead_x = None if lead_gap_m is None else lead_gap_m
        self.lead_v, self.lead_until_s = lead_v, lead_until_s
        self.rows = []

    def command_speed(self, vid, v):
        self.cmd = v

    def _lead(self):
        return self.lead_x is not None and self.t < self.lead_until_s

    def leader_gap_m(self, vid, look):
        if not self._lead() or self.lead_x - self.x > look:
            return None, math.inf, math.nan
        return "lead", self.lead_x - self.x, self.lead_v

    def state(self):
        return EcoState("veh", round(self.t, 6), "e", "e_0", self.x, self.v, V_LIM, None, -1, math.inf)

    def step(self):
        target = V_LIM if self.cmd is None else self.cmd
        v = min(max(target, self.v - 4.5 * self.step_s), self.v + 2.6 * self.step_s)
        allowed = v
        if self._lead():   # SUMO's safe speed: keep 2.5 m + 1 s behind the leader
            v = max(min(v, (self.lead_x - self.x - 2.5) / 1.0), 0.0)
            self.lead_x += self.lead_v * self.step_s
        self.x += v * self.step_s
        self.t += self.step_s
        self.v = v
        self.rows.append((self.t, self.x, v, self.cmd, v < allowed - 0.05))


@pytest.fixture(scope="module")
def parts():
    return dict(params=load_plan_follow_params(), eco=load_ecodrive_params(), limits=DrivingLimits(V_LIM))


def _plan(n=60):
    t = np.arange(n, dtype=float)
    return np.clip(10.0 + 0.5 * t, 0.0, 16.0)   # 10 m/s, speeding up at 0.5 m/s^2 to 16 m/s


def _follow(road, v, parts, t_end):
    f = PlanFollower(road, "veh", SpeedPlanTrace(v), **parts)
    while road.t < t_end - 1e-9:
        f.update(road.state())
        road.step()
    return f


def test_speed_plan_trace_is_the_plants_trapezoid_and_time_at_inverts_it():
    v = np.array([0.0, 2.0, 4.0, 4.0, 1.0])
    p = SpeedPlanTrace(v)
    np.testing.assert_allclose(p.position(np.arange(6.0)), [0.0, 1.0, 4.0, 8.0, 10.5, 11.5])
    assert p.distance_m == pytest.approx(11.5) and p.end_position_m == pytest.approx(10.5)
    assert p.position(0.5) == pytest.approx(0.25)       # v = 2 t within the first second: x = t^2
    for x in (0.25, 3.0, 9.7, 11.5):
        assert p.position(p.time_at(x)) == pytest.approx(x, abs=1e-9)
    assert math.isnan(p.time_at(12.0))
    with pytest.raises(ValueError, match="at least 2 finite speeds"):
        SpeedPlanTrace([3.0])


def test_free_road_the_plan_is_driven_as_planned(parts):
    v = _plan()
    road = Road()
    f = _follow(road, v, parts, 59.0)
    log = f.log_frame()
    plan = SpeedPlanTrace(v)
    t, x, vv = (np.array([r[i] for r in road.rows]) for i in range(3))
    assert np.sqrt(np.mean((vv - plan.speed(t)) ** 2)) < 0.15
    assert abs(x[-1] - plan.position(t[-1])) < 1.5
    assert not log["capped"].any()
    # the command never rises faster than the acceleration limit
    assert np.diff(log["v_cmd_mps"]).max() <= parts["limits"].a_max_mps2 * 0.1 + 1e-9


def test_a_slow_leader_caps_the_command_and_the_lag_is_made_up_after_it_leaves(parts):
    v = _plan()
    road = Road(lead_gap_m=30.0, lead_v=8.0, lead_until_s=10.0)
    f = _follow(road, v, parts, 59.0)
    log = f.log_frame()
    held = log[log["t_s"] < 10.0]
    assert held["capped"].any() and held["lag_m"].max() > 20.0
    p = parts["params"]
    # the catch-up is bounded: plan + max_correction, never above the speed limit
    assert (log["v_wanted_mps"] <= np.minimum(log["v_plan_mps"] + p.max_correction_mps, V_LIM) + 1e-9).all()
    assert log["v_wanted_mps"].max() > log["v_plan_mps"].max()   # it does catch up
    assert log["lag_m"].iloc[-1] < p.position_deadband_m + 0.5 < log["lag_m"].max()


def test_plan_departure_reports_arrival_delays_overrides_and_caps():
    v = np.full(20, 10.0)
    t = np.round(np.arange(0.0, 21.0, 0.1), 1)
    traj = pd.DataFrame({"t_s": 100.0 + t, "pos_m": 9.0 * t, "v_mps": 9.0, "v_cmd_mps": 10.0,
                         "override": t < 2.0, "lane_id": "e_0"})
    log = pd.DataFrame({"t_plan_s": t, "lag_m": t, "capped": t < 1.0})
    cross = pd.DataFrame({"tls_id": ["I1"], "t_cross_s": [100.0 + 90.0 / 9.0], "signal_state": ["G"]})
    d = plan_departure(v, PlanDrive(traj, cross, log, 100.0, 100.0), [Arrival(90.0, 5.0, 15.0, "I1")])
    assert d["rms_speed_diff_mps"] == pytest.approx(1.0)
    assert d["override_s"] == pytest.approx(2.0) and d["capped_s"] == pytest.approx(1.0)
    assert d["stop_bars"][0]["t_planned_s"] == pytest.approx(9.0)
    assert d["stop_bars"][0]["delay_s"] == pytest.approx(1.0) and d["red_crossings"] == 0


def test_in_sumo_a_plan_the_traffic_allows_is_driven_closely_and_on_green(parts):
    """A plan the traffic allows — the eco controller's own drive of the same vehicle in the same
    traffic (released early, its first 100 s) — driven again as a plan departs little from it and
    never crosses on red: the traffic is the same, and the follower commands like the controller."""
    cfg = CorridorConfig.defaults(n_vehicles=1)
    st = load_settings()
    runs, _ = simulate_batch(3, [("veh", 60.0, 0)], "eco", cfg, st)
    ref = trace_1s(runs["veh"].trajectory).iloc[:100]
    d = drive_plan(ref["v_mps"].to_numpy(), seed=3, release_s=60.0, lane=0, eco=st.ecodrive, limits=st.limits,
                   t0_s=float(ref["t_abs_s"].iloc[0]), demand_scale=cfg.demand_scale, files=st.files)
    dep = plan_departure(ref["v_mps"].to_numpy(), d)
    assert d.inserted_s == pytest.approx(float(ref["t_abs_s"].iloc[0]))   # same traffic up to the insertion
    assert dep["rms_speed_diff_mps"] < 0.2 and dep["red_crossings"] == 0 and dep["lag_max_m"] < 3.0
    # the drive ends where the plan's last sample is (part of the route)
    assert d.trajectory["pos_m"].iloc[-1] == pytest.approx(SpeedPlanTrace(ref["v_mps"]).end_position_m, abs=2.5)
    assert len(d.trajectory) < 1100
