"""A global reference for one approach: DP over (time, position, speed, SOC) with the A/C plan held.

Problem
-------
One approach (a link between two stop bars, :class:`~hevptm.formulations.blocks.longitudinal.DrivingTask`):
``N`` steps of 1 s from the start speed ``v0`` at position 0 to the end speed ``v_end`` at the
distance ``L`` (the last step holds its speed, the plant's convention), the stop bar's green window
(not passed before it opens, passed when it closes), speed in ``[0, v_max]``, acceleration in
``[-b_max, a_max]``.  The A/C commands are held at a given plan, so the cabin states are fixed; the
A/C load still follows the speed through η_AC: ``P_A/C,k = P_comp,k / η_AC(v̄_k) + P_bl,k``
(:func:`hevptm.formulations.cabin.ac_power_at_eta_w`; ``P_comp,k`` is the compressor's power at η = 1).
Minimize the fuel energy plus the equivalent-energy charge of the terminal SOC change (the
simulator's ``energy_equiv_mj``) over the speed and the power split (engine off, or on with ``n_pmg``
M/G power levels, :func:`hevptm.solvers.dp_controls.control_set`; on the physical pack also the engine alone
with the M/G idle, the no-load knee of its loss, as the study's DP has it).

Grid
----
Stages are the 1-s steps; the state is (position, speed, SOC).  Speeds are multiples of ``dv`` (the
start speed at node 0 and the end speed at the last two nodes are the task's own), positions a
lattice of step ``dv/2``: a step's distance is its mean speed, so a move from grid speed to grid
speed lands exactly on the lattice — no interpolation in position or speed.  The lattice is shifted
per node so that the first step (from ``v0``) and the last two (to and at ``v_end``) land on it too.
The SOC is a uniform grid of step ``h`` around the start SOC (within the battery window), with the
cost-to-go interpolated linearly (a node next to an infeasible one is infeasible).  The terminal
set is the reachable lattice point nearest to ``L`` (a path's distance keeps the parity of
``(v0 + v_end)/dv``, so within ``dv/2`` of ``L``; the returned speed trace is scaled by ``L / x_N``
so that it drives exactly ``L``) at the end speed with the SOC within
``max(tol, h)`` of the start, charged at the equivalent-energy factor.  On the physical pack the
SOC increments of the controls are evaluated at the start SOC (its dependence on SOC is weak, a
few per mille over the ±2 % the grid spans).  The jerk limit of the NLPs is **not** imposed (it
would add the acceleration to the state): the reference is a relaxation of their constraint set,
so on a converged grid no local method can beat it.

Road grade: the task's grade of every step (:attr:`DrivingTask.grade_rad`, from the trace the task
was cut from; flat when it has none) enters every transition's wheel power through the one road-load
function (:func:`hevptm.formulations.vehicle.wheel_power_w`), as in the study's DP, the MILP and the
blocks: it is the grade the task's reference trace meets at each second.  On a constant grade that
is exact for any speed (the potential energy ``m g Δz`` of the approach is charged whatever the
path); where the grade varies the reference's timing of the hills is the task's, and its plan is
scored, like every method's, by the plant replay with the grade placed by distance
(:func:`hevptm.sim.replay.repair_and_replay`, ``road``).  A flat task gives today's loads to the
last bit (``rr + 0.0``).

The optimum is global on this grid (exhaustive Bellman recursion over the states reachable from
the start); it is scored like every other plan, by the plant replay of its speed with the held A/C
commands and the power split repaired by the study's DP.  The backward pass is compiled (Numba,
like :mod:`hevptm.solvers.dp_kernels`) and visits only the (position, speed) states reachable
from the start; the policy is stored as one ``uint16`` per state.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numba import njit

from hevptm.formulations import cabin as cab
from hevptm.formulations import powertrain as pt
from hevptm.formulations.battery import battery_model
from hevptm.formulations.blocks.longitudinal import DrivingTask, check_task
from hevptm.formulations.params import (ParameterError, PlantParams, Validated, build_section, data_path, param,
                                        read_param_file)
from hevptm.formulations.vehicle import split_braking, traction_power_w, wheel_power_w
from hevptm.solvers.dp_controls import control_set

__all__ = ["ReferenceGrid", "ReferenceSolution", "ReferenceInfeasibleError", "load_grid", "solve_reference",
           "GRID_FILE", "GRID_NAMES"]

GRID_FILE = "reference_dp.yaml"
#: The grids of ``data/reference_dp.yaml``, coarse first.
GRID_NAMES = ("coarse", "fine", "finest")
_NONE = np.uint16(65535)


class ReferenceInfeasibleError(ParameterError):
    """No path on the grid meets the approach (window, end state, SOC window)."""


@dataclass(frozen=True)
class ReferenceGrid(Validated):
    """A grid of the reference DP (``data/reference_dp.yaml``)."""

    SECTION = "reference_dp"
    dv_mps: float = param(0.1, 5.0, "m/s", "speed grid step (position lattice dv/2)")
    soc_step_pct: float = param(0.01, 1.0, "%", "SOC grid step")
    soc_span_pct: float = param(0.1, 20.0, "%", "SOC grid spans the start SOC +- this")
    n_pmg: int = param(2, 64, "-", "engine-on M/G power levels per step")


def load_grid(name: str, path: str | Path | None = None) -> ReferenceGrid:
    """Grid ``name`` (:data:`GRID_NAMES`) of ``data/reference_dp.yaml`` (or ``path``)."""
    if name not in GRID_NAMES:
        raise ParameterError(f"grid = {name!r}; allowed {list(GRID_NAMES)}")
    f = Path(path) if path else data_path(GRID_FILE)
    return build_section(ReferenceGrid, read_param_file(f).get(name), f"{f} [{name}]")


@dataclass
class ReferenceSolution:
    """The reference DP's optimum on one approach.

    ``v_mps``: the speed trace (``N`` samples, 1 s; scaled by ``scale`` = L / lattice distance);
    ``value_j``: the DP's optimum (fuel + terminal SOC charge) [J]; ``soc_end_pct``: its terminal SOC
    on the grid [%]; ``states``: (position, speed) states visited; ``solve_s``: wall time [s].
    """

    v_mps: np.ndarray
    value_j: float
    soc_end_pct: float
    scale: float
    states: int
    soc_points: int
    solve_s: float
    grid: ReferenceGrid


# ------------------------------------------------------------------------------ compiled passes
@njit(cache=True)
def _forward_reach(n, nv, jlo, jhi, dj, pid, anyok, alive):
    """Mark the (position, speed) states reachable from the start, node by node."""
    for k in range(n):
        for j in range(alive.shape[1]):
            for ia in range(nv[k]):
                if not alive[k, j, ia]:
                    continue
                for ib in range(nv[k + 1]):
                    r = pid[k, ia, ib]
                    if r < 0 or not anyok[r]:
                        continue
                    j2 = j + dj[k, ia, ib]
                    if jlo[k + 1] <= j2 <= jhi[k + 1]:
                        alive[k + 1, j2, ib] = True


@njit(cache=True)
def _backward(n, nv, jlo, jhi, dj, pid, fuel, dcell, valid, alive, xa, width, off, j_end, phi, pol):
    """Bellman recursion from the terminal set; returns the cost-to-go at node 0 (position, speed, SOC)."""
    nx, vmax = alive.shape[1], alive.shape[2]
    ns = phi.size
    nc = fuel.shape[1]
    inf = np.inf
    jn = np.full((nx, vmax, ns), inf)
    live = np.zeros((nx, vmax), dtype=np.bool_)   # next states with a finite cost-to-go somewhere
    for i in range(ns):
        jn[j_end, 0, i] = phi[i]
        live[j_end, 0] = live[j_end, 0] or phi[i] < inf
    for k in range(n - 1, -1, -1):
        jc = np.full((nx, vmax, ns), inf)
        for j in range(xa[k], xa[k] + width[k]):
            for ia in range(nv[k]):
                if not alive[k, j, ia]:
                    continue
                base = off[k] + ((j - xa[k]) * vmax + ia) * ns
                for ib in range(nv[k + 1]):
                    r = pid[k, ia, ib]
                    if r < 0:
                        continue
                    j2 = j + dj[k, ia, ib]
                    if j2 < jlo[k + 1] or j2 > jhi[k + 1] or not alive[k + 1, j2, ib] or not live[j2, ib]:
                        continue
                    for c in range(nc):
                        if not valid[r, c]:
                            continue
                        f = fuel[r, c]
                        d = dcell[r, c]
                        o = int(math.floor(d))
                        w = d - o
                        if w > 1.0 - 1e-9:
                            o += 1
                            w = 0.0
                        code = ib * nc + c
                        if w < 1e-9:
                            for i in range(ns):
                                i2 = i + o
                                if i2 < 0 or i2 >= ns:
                                    continue
                                tot = f + jn[j2, ib, i2]
                                if tot < jc[j, ia, i]:
                                    jc[j, ia, i] = tot
                                    pol[base + i] = code
                        else:
                            for i in range(ns):
                                i2 = i + o
                                if i2 < 0 or i2 + 1 >= ns:
                                    continue
                                a = jn[j2, ib, i2]
                                b = jn[j2, ib, i2 + 1]
                                if a == inf or b == inf:
                                    continue
                                tot = f + a + w * (b - a)
                                if tot < jc[j, ia, i]:
                                    jc[j, ia, i] = tot
                                    pol[base + i] = code
        live = np.zeros((nx, vmax), dtype=np.bool_)
        for j in range(xa[k], xa[k] + width[k]):
            for ia in range(nv[k]):
                for i in range(ns):
                    if jc[j, ia, i] < inf:
                        live[j, ia] = True
                        break
        jn = jc
    return jn


# ------------------------------------------------------------------------------ the problem
def _node_speeds(task: DrivingTask, dv: float) -> list:
    grid = np.arange(int(math.floor(task.v_max_mps / dv + 1e-9)) + 1) * dv
    n = task.duration_s
    return [np.array([task.v0_mps])] + [grid] * (n - 2) + [np.array([task.v_end_mps])] * 2


def solve_reference(task: DrivingTask, plant: PlantParams, p_comp_w, p_bl_w, soc0_pct: float, grid: ReferenceGrid,
                    soc_tol_pct: float) -> ReferenceSolution:
    """The reference DP's optimum of speed and power split on ``grid`` (module notes).

    Parameters
    ----------
    task : DrivingTask
        The approach (``hold_last``, an end speed, at least 3 s).
    plant : PlantParams
    p_comp_w, p_bl_w : array (N,)
        The held A/C plan's compressor power at η_AC = 1 and blower power per step [W].
    soc0_pct : float
        Start SOC [%].
    grid : ReferenceGrid
    soc_tol_pct : float
        Terminal SOC tolerance [%] (the grid's terminal set is ``max(tol, h)`` wide).

    Returns
    -------
    ReferenceSolution

    Raises
    ------
    ReferenceInfeasibleError
        No path on the grid meets the approach.
    """
    t0 = time.perf_counter()
    check_task(task)
    if not task.hold_last or task.v_end_mps is None or task.duration_s < 3:
        raise ParameterError("the reference DP needs a task of at least 3 s with an end speed and hold_last")
    n, L = int(task.duration_s), float(task.distance_m)
    p_comp = np.asarray(p_comp_w, float)
    p_bl = np.asarray(p_bl_w, float)
    if p_comp.shape != (n,) or p_bl.shape != (n,):
        raise ParameterError(f"p_comp_w and p_bl_w need {n} values, got {p_comp.shape} and {p_bl.shape}")
    dt = plant.battery.dt_s
    dv = grid.dv_mps
    dx = 0.5 * dv * dt
    speeds = _node_speeds(task, dv)
    nv = np.array([s.size for s in speeds], dtype=np.int64)
    vmax = int(nv.max())
    # per-node lattice offsets c_k (position of lattice index j at node k: c_k + j dx)
    c = np.zeros(n + 1)
    for k in range(n):
        c[k + 1] = (c[k] + 0.5 * (speeds[k][0] + speeds[k + 1][0]) * dt) % dx
    nx = int(math.floor((L + dx) / dx)) + 2
    jlo = np.zeros(n + 1, dtype=np.int64)
    jhi = np.array([int(math.floor((L + 0.5 * dx - c[k]) / dx)) for k in range(n + 1)], dtype=np.int64)
    for arr in task.arrivals:
        ko = int(math.floor(arr.t_open_s + 1e-9))
        kc = int(math.ceil(arr.t_close_s - 1e-9))
        jhi[ko] = min(jhi[ko], int(math.floor((arr.position_m - c[ko]) / dx + 1e-9)))
        jlo[kc] = max(jlo[kc], int(math.ceil((arr.position_m - c[kc]) / dx - 1e-9)))
    # the end: the lattice point nearest to L that a path reaches (the sum of a path's mean speeds
    # keeps the parity of v0/dv + v_end/dv, so every other point of the lattice is reached)
    j_round = int(round((L - c[n]) / dx))
    jlo[n], jhi[n] = j_round - 1, j_round + 1

    # transitions (k, ia, ib): lattice shift, acceleration limit, loads, split controls
    dj = np.zeros((n, vmax, vmax), dtype=np.int64)
    pid = np.full((n, vmax, vmax), -1, dtype=np.int64)
    rows_vbar, rows_acc, rows_k = [], [], []
    n_rows = 0
    for k in range(n):
        va, vb = speeds[k][:, None], speeds[k + 1][None, :]
        shift = (c[k] + 0.5 * (va + vb) * dt - c[k + 1]) / dx
        dj[k, :nv[k], :nv[k + 1]] = np.rint(shift).astype(np.int64)
        if np.max(np.abs(shift - np.rint(shift))) > 1e-6:
            raise AssertionError("reference DP: a transition leaves the position lattice")
        acc = (vb - va) / dt
        ok = (acc >= -task.b_max_mps2 - 1e-9) & (acc <= task.a_max_mps2 + 1e-9)
        ia, ib = np.nonzero(ok)
        pid[k, ia, ib] = n_rows + np.arange(ia.size)
        n_rows += ia.size
        rows_vbar.append(0.5 * (speeds[k][ia] + speeds[k + 1][ib]))
        rows_acc.append(acc[ia, ib])
        rows_k.append(np.full(ia.size, k))
    vbar, acc, kk = (np.concatenate(x) for x in (rows_vbar, rows_acc, rows_k))
    grade = task.steps_grade_rad()  # the task's grade of each step (0.0 on a flat task; module notes)
    p_wheel = wheel_power_w(vbar, acc, plant.vehicle, grade[kk] if np.ndim(grade) else grade)
    p_trac = split_braking(traction_power_w(p_wheel, plant.vehicle), plant.motor)[0]
    p_ac = p_comp[kk] / cab.eta_ac(vbar, plant.cabin) + p_bl[kk]
    h = grid.soc_step_pct
    ctl = control_set(p_trac, p_ac, plant, grid.n_pmg, check=False, grid="pmg", soc_pct=float(soc0_pct))
    if battery_model(plant).state_dependent:
        # the pack's M/G loss has a no-load knee at P_M/G = 0: the engine alone (M/G idle) is a control of its
        # own, as in the study's DP (column 3 of the lattice control set); uniform levels would miss it
        idle = control_set(p_trac, p_ac, plant, 2, check=False, grid="lattice", h_pct=h, n_sub=1,
                           soc_pct=float(soc0_pct), levels=False)
        ctl = {k: np.concatenate([ctl[k], idle[k][:, 3:4]], axis=1) for k in ("fuel_j", "dsoc_pct", "valid")}
    valid = np.ascontiguousarray(ctl["valid"])
    fuel = np.ascontiguousarray(np.where(valid, ctl["fuel_j"], np.inf))
    dcell = np.ascontiguousarray(ctl["dsoc_pct"] / h)
    anyok = valid.any(axis=1)

    # SOC grid around the start, inside the battery window; terminal charge
    bat = plant.battery
    m_lo = min(int(math.floor(grid.soc_span_pct / h + 1e-9)), int(math.floor((soc0_pct - bat.soc_min_pct) / h + 1e-9)))
    m_hi = min(int(math.floor(grid.soc_span_pct / h + 1e-9)), int(math.floor((bat.soc_max_pct - soc0_pct) / h + 1e-9)))
    soc = soc0_pct + h * np.arange(-m_lo, m_hi + 1)
    phi = pt.equivalent_energy_j(0.0, soc0_pct, soc, plant.engine, battery_model(plant), plant.accounting)
    phi = np.where(np.abs(soc - soc0_pct) <= max(soc_tol_pct, h) + 1e-9, np.asarray(phi, float), np.inf)

    alive = np.zeros((n + 1, nx, vmax), dtype=np.bool_)
    alive[0, 0, 0] = True
    _forward_reach(n, nv, jlo, jhi, dj, pid, anyok, alive)
    ends = [j for j in sorted(range(j_round - 1, j_round + 2), key=lambda j: abs(c[n] + j * dx - L))
            if 0 <= j < nx and alive[n, j, 0]]
    if not ends:
        raise ReferenceInfeasibleError(f"reference DP: the end of the approach ({L:.1f} m at {task.v_end_mps:.2f} m/s "
                                       f"after {n} s) cannot be reached on the {dv:g}-m/s grid within its window")
    j_end = ends[0]
    alive[n] = False
    alive[n, j_end, 0] = True
    jlo[n] = jhi[n] = j_end
    xa = np.zeros(n + 1, dtype=np.int64)
    width = np.zeros(n + 1, dtype=np.int64)
    for k in range(n + 1):
        js = np.nonzero(alive[k].any(axis=1))[0]
        xa[k], width[k] = js[0], js[-1] - js[0] + 1
    off = np.concatenate([[0], np.cumsum(width[:n] * vmax * soc.size)]).astype(np.int64)
    pol = np.full(int(off[-1]), _NONE, dtype=np.uint16)
    if vmax * fuel.shape[1] >= int(_NONE):
        raise ParameterError(f"reference DP: {vmax} speeds x {fuel.shape[1]} controls do not fit the policy's codes")
    j0 = _backward(n, nv, jlo, jhi, dj, pid, fuel, dcell, valid, alive, xa, width, off, j_end, phi, pol)
    i_start = m_lo
    value = float(j0[0, 0, i_start])
    if not np.isfinite(value):
        raise ReferenceInfeasibleError(f"reference DP: no split on the grid meets the approach's SOC condition "
                                       f"(±{max(soc_tol_pct, h):g} % of {soc0_pct:g} %)")
    # rollout: the policy at the SOC node nearest to the SOC the chosen controls reach
    v = np.empty(n + 1)
    v[0] = speeds[0][0]
    j, ia, s_pct, i = 0, 0, float(soc0_pct), i_start
    nc = fuel.shape[1]
    for k in range(n):
        code = int(pol[off[k] + ((j - xa[k]) * vmax + ia) * soc.size + i])
        if code == int(_NONE):
            raise ReferenceInfeasibleError(f"reference DP: the rollout left the feasible set at step {k}")
        ib, cc = divmod(code, nc)
        s_pct += float(ctl["dsoc_pct"][pid[k, ia, ib], cc])
        j += int(dj[k, ia, ib])
        ia = ib
        i = int(np.clip(round((s_pct - soc[0]) / h), 0, soc.size - 1))
        v[k + 1] = speeds[k + 1][ib]
    x_end = c[n] + j_end * dx
    scale = L / x_end if x_end > 0 else 1.0
    return ReferenceSolution(v[:n] * scale, value, s_pct, float(scale), int(alive.sum()), int(soc.size),
                             time.perf_counter() - t0, grid)
