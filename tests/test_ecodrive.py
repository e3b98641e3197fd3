"""Eco-driving controller (whole link) on a one-light stand-in for the SUMO interface."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hevptm.formulations import queue as q
from hevptm.formulations.params import load_plant
from hevptm.formulations import speed_profile as sp
from hevptm.formulations.speed_profile import DrivingLimits
from hevptm.control.ecodrive import EcoDriver, load_ecodrive_params
from hevptm.sim.sumo import EcoState

V_LIM = 17.88
BAR_M = 600.0  # stop bar of the one light "L", measured from the start [m]
PLAN = ([50.0, 4.0, 2.0, 38.0, 4.0, 2.0], ["Gr", "yr", "rr", "rG", "ry", "rr"])  # link 0: green 0-50 s of 100


class OneLight:
    """A vehicle on a straight road with one fixed-time light; follows the command within SUMO's limits."""

    step_s = 0.1

    def __init__(self, x0=0.0, v0=V_LIM, t0=0.0, red_stops=True):
        self.x, self.v, self.t, self.cmd = x0, v0, t0, None
        self.red_stops = red_stops
        self.log = []

    def _phase(self, t):
        ends = np.cumsum(PLAN[0])
        start = t - t % ends[-1]
        k = int(np.searchsorted(ends, t - start, side="right"))
        return k, float(start + ends[k])

    def spat_for_vehicle(self, vid):
        if self.x >= BAR_M:
            return None
        k, nxt = self._phase(self.t)
        return q.spat_from_plan(PLAN[0], PLAN[1], 0, k, nxt, self.t, "L")

    def command_speed(self, vid, v):
        self.cmd = v

    def leader_gap_m(self, vid, look):
        return None, math.inf, math.nan

    def predict_queue(self, vid, params):
        return q.predict_queue(self.t, BAR_M - self.x, self.v, [], self.spat_for_vehicle(vid), params)

    def state(self):
        ahead = self.x < BAR_M
        return EcoState("eco", round(self.t, 6), "e", "e_0", self.x, self.v, V_LIM, "L" if ahead else None,
                        0 if ahead else -1, BAR_M - self.x if ahead else math.inf)

    def step(self):
        target = V_LIM if self.cmd is None else self.cmd
        v = min(max(target, self.v - 4.5 * self.step_s), self.v + 2.6 * self.step_s)
        spat = self.spat_for_vehicle("eco")
        if self.red_stops and spat is not None and not spat.is_green:
            gap = BAR_M - self.x
            v = min(v, math.sqrt(max(2.0 * 4.5 * max(gap - 0.5, 0.0), 0.0)))  # SUMO's red-light check
        x_new = self.x + 0.5 * (self.v + v) * self.step_s
        if self.x < BAR_M <= x_new:
            self.log.append(("cross", self.t + self.step_s, spat.state if spat else "?"))
        self.x, self.v, self.t = x_new, v, self.t + self.step_s
        self.log.append(("step", self.t, self.x, self.v, self.cmd))


@pytest.fixture(scope="module")
def parts():
    lim = DrivingLimits(V_LIM)
    return dict(params=load_ecodrive_params(), queue_params=q.load_queue_params(), limits=lim, plant=load_plant())


def _drive(sim, parts, comm_range_m=500.0, t_end=120.0):
    drv = EcoDriver(sim, comm_range_m, **parts)
    while sim.t < t_end:
        drv.update("eco", sim.state())
        sim.step()
    return drv


def test_out_of_range_it_cruises_at_the_limit_and_plans_at_range_entry(parts):
    sim = OneLight(x0=0.0, v0=V_LIM, t0=0.0)
    drv = _drive(sim, parts, comm_range_m=200.0, t_end=60.0)
    steps = [r for r in sim.log if r[0] == "step"]
    before = [r for r in steps if r[2] < BAR_M - 200.0 - 20.0]
    assert all(r[4] == pytest.approx(V_LIM) for r in before)  # commanded, not handed to a driver model
    plans = drv.plans["eco"]
    assert plans[0]["reason"] == "range" and plans[0]["dist_m"] == pytest.approx(200.0, abs=2.0)
    assert len(drv.predictions["eco"]) == 1


def test_it_waits_at_red_and_departs_gently_on_green(parts):
    # standing 30 m before the bar at t = 60 s (red until 100 s)
    sim = OneLight(x0=BAR_M - 30.0, v0=0.0, t0=60.0)
    _drive(sim, parts, t_end=140.0)
    steps = np.array([r[1:] for r in sim.log if r[0] == "step"], dtype=float)
    t, x, v, cmd = steps.T
    red = t < 100.0
    assert np.all(cmd[red] == 0.0) and np.all(v[red] == 0.0)
    crossing = [r for r in sim.log if r[0] == "cross"]
    assert crossing and crossing[0][2] in "Gg" and crossing[0][1] > 100.0
    # the launch follows the Eq. (4) departure: acceleration within the limit, jerk-limited start
    acc = np.diff(v[~red]) / 0.1
    assert acc.max() <= parts["limits"].a_max_mps2 + 1e-6
    assert acc[:3].max() < 0.5  # no jump: the acceleration builds up at the jerk limit
    assert v[-1] == pytest.approx(V_LIM, abs=0.05)  # back to the cruise speed


def test_an_approach_plan_meets_its_green_without_a_stop(parts):
    # 500 m from the bar at 17.88 m/s at t = 55 s, red until 100 s: arriving at the green's start
    # needs an average 10.8 m/s, below the paper's minimum cruise speed, but a stop profile would
    # still be rolling then: a slow-down that passes without stopping
    sim = OneLight(x0=BAR_M - 501.0, v0=V_LIM, t0=55.0)
    drv = _drive(sim, parts, t_end=130.0)
    crossing = [r for r in sim.log if r[0] == "cross"]
    assert len(crossing) == 1 and crossing[0][2] in "Gg" and crossing[0][1] >= 100.0
    plan = drv.plans["eco"][0]
    assert plan["profile_type"] == "slow_down" and "below the minimum cruise speed" in plan["message"]
    steps = np.array([r[1:] for r in sim.log if r[0] == "step"], dtype=float)
    # the speed never falls below the plan's arrival speed (no stop); the paper's stop would still be rolling
    # at the window start, the slow-down is not slower than that
    v_glide = sp.profile_speed(plan["t_arr_s"] - plan["t_plan_s"], sp.stop_params(V_LIM, plan["dist_m"]))
    assert steps[:, 2].min() >= plan["v_arrival_mps"] - 0.1 and plan["v_arrival_mps"] >= v_glide - 1e-6 > 0.5
    assert np.isfinite(steps[:, 3]).all()
