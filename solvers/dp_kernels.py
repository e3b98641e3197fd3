"""Compiled backward pass of the power-split DP (:func:`hevptm.solvers.dp.solve_dp`).

The whole backward recursion runs in one compiled function (Numba), so the per-step cost is the
Bellman minimization itself, without the interpreter's per-step overhead that dominates a NumPy
kernel on coarse grids.  It evaluates exactly what :func:`hevptm.solvers.dp_numpy.evaluate` evaluates —
linear interpolation of the cost-to-go on the augmented node set ``{b_lo, inner grid points, b_hi}``,
a candidate feasible iff it lands in ``[b_lo - tol, b_hi + tol]`` — for two kinds of controls:

*generic* controls (engine off, the two ends of the engine-on range, or every level of a
``"pmg"`` control grid)
    an increment per control, either SOC-independent (``A = 1`` anchor) or tabulated at ``A``
    anchor SOCs and interpolated linearly in SOC (the physical pack);
*lattice* controls
    SOC increments ``t · dl`` with ``dl = h / m``: the next state of grid state ``i`` is the fine
    point ``i m + t`` of the SOC grid refined ``m`` times, so the interpolated cost-to-go of every
    lattice control is one look-up in a per-step fine table ``F`` (no search, no weights).  The
    stage cost is either one value per level (Eq. 3: the increment, hence the control, does not
    depend on SOC) or, for the physical pack, a quadratic expansion per block of grid states of
    the fuel cost in the pack's terminal power (see :func:`backward_pass`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from hevptm.formulations import powertrain as pt
from hevptm.formulations.battery import battery_model

#: Cost-to-go above this value is "unreachable" [J].
UNREACHABLE = 1e20


@njit(cache=True)
def _interp_aug(X, J, x0, h, i_first, i_last, b_lo, b_hi, J_lo, J_hi, tol):
    """Cost-to-go at state ``X`` (inf when infeasible): ``np.interp`` on the augmented nodes."""
    if X < b_lo - tol or X > b_hi + tol:
        return np.inf
    if b_hi - b_lo <= tol:
        return J_lo
    if X <= b_lo:
        return J_lo
    if X >= b_hi:
        return J_hi
    if i_first > i_last:
        v = J_lo + (X - b_lo) * ((J_hi - J_lo) / (b_hi - b_lo))
    else:
        xf = x0 + h * i_first
        xl = x0 + h * i_last
        if X < xf:
            v = J_lo + (X - b_lo) * ((J[i_first] - J_lo) / (xf - b_lo))
        elif X >= xl:
            if X == xl:
                return J[i_last] if J[i_last] < np.inf else np.inf
            v = J[i_last] + (X - xl) * ((J_hi - J[i_last]) / (b_hi - xl))
        else:
            c = int(np.floor((X - x0) / h))
            if c < i_first:
                c = i_first
            if c > i_last - 1:
                c = i_last - 1
            xc = x0 + h * c
            if X == xc:
                v = J[c]
            else:
                v = J[c] + (X - xc) * ((J[c + 1] - J[c]) / h)
    if not np.isfinite(v):
        return np.inf
    return v


@njit(cache=True)
def _inside(x0, h, n_s, b_lo, b_hi, tol):
    """First and last grid index strictly inside ``(b_lo, b_hi)`` (as :func:`hevptm.solvers.dp_numpy.inside`)."""
    i_first = max(int(np.floor((b_lo + tol - x0) / h)) + 1, 0)
    i_last = min(int(np.ceil((b_hi - tol - x0) / h)) - 1, n_s - 1)
    return i_first, i_last


@njit(cache=True)
def _anchor(x, xa0, dxa, n_a):
    """Anchor cell and weight of SOC ``x`` on the uniform anchor grid (clamped at its ends)."""
    if n_a == 1:
        return 0, 0.0
    u = (x - xa0) / dxa
    a = int(np.floor(u))
    if a < 0:
        a = 0
    if a > n_a - 2:
        a = n_a - 2
    return a, u - a


@njit(cache=True)
def _gd(gd, k, g, a, w, n_a):
    """Increment of generic control ``g`` of step ``k`` at anchor cell ``a``, weight ``w``."""
    if n_a == 1:
        return gd[k, g, 0]
    return gd[k, g, a] + w * (gd[k, g, a + 1] - gd[k, g, a])


@njit(cache=True, fastmath=True, boundscheck=False)
def _lattice_min(Jv, i0, i1, cost, n_l, t_lo, m, FR, n_col, c_min):
    """``Jv[i] = min(Jv[i], cost[l] + FR[r, i + o - c_min])`` for the states ``i0..i1`` and the
    lattice levels ``t = t_lo + l = o m + r`` (``FR`` flattened, rows of ``n_col``).  The indices
    are unsigned (all are ≥ 0 by construction), so the inner loop needs no wrap-around test and
    vectorizes; ``fastmath`` is safe: no NaN enters (``FR`` holds inf, never NaN)."""
    n = np.uint64(i1 - i0 + 1)
    u0 = np.uint64(i0)
    for l in range(n_l):
        t = t_lo + l
        o = t // m
        start = np.uint64((t - o * m) * n_col + o - c_min + i0)
        c = cost[l]
        for j in range(n):
            Jv[u0 + j] = min(Jv[u0 + j], c + FR[start + j])


@njit(cache=True, fastmath=True, boundscheck=False)
def _quadratic_run(jv, ss, n, C0, C1, C2, b, l_a, t_a, t_b, m, FR, n_col, c_off):
    """``jv[j] = min(jv[j], min_t C0 + s_j (C1 + s_j C2) + FR[r, j + o + c_off])`` for ``j < n`` over the
    levels ``t = o m + r`` in ``t_a .. t_b`` (table column ``t - t_a + l_a``), four levels per pass
    over the states, so each ``jv[j]`` and ``s_j`` is loaded once per four levels (the loop vectorizes)."""
    t = t_a
    while t + 3 <= t_b:
        l = t - t_a + l_a
        a0, a1, a2, a3 = C0[b, l], C0[b, l + 1], C0[b, l + 2], C0[b, l + 3]
        b0, b1, b2, b3 = C1[b, l], C1[b, l + 1], C1[b, l + 2], C1[b, l + 3]
        e0, e1, e2, e3 = C2[b, l], C2[b, l + 1], C2[b, l + 2], C2[b, l + 3]
        o0, o1, o2, o3 = t // m, (t + 1) // m, (t + 2) // m, (t + 3) // m
        p0 = (t - o0 * m) * n_col + o0 + c_off
        f0 = FR[p0:p0 + n]
        p1 = (t + 1 - o1 * m) * n_col + o1 + c_off
        f1 = FR[p1:p1 + n]
        p2 = (t + 2 - o2 * m) * n_col + o2 + c_off
        f2 = FR[p2:p2 + n]
        p3 = (t + 3 - o3 * m) * n_col + o3 + c_off
        f3 = FR[p3:p3 + n]
        for j in range(n):
            s = ss[j]
            v0 = a0 + s * (b0 + s * e0) + f0[j]
            v1 = a1 + s * (b1 + s * e1) + f1[j]
            v2 = a2 + s * (b2 + s * e2) + f2[j]
            v3 = a3 + s * (b3 + s * e3) + f3[j]
            jv[j] = min(min(jv[j], min(v0, v1)), min(v2, v3))
        t += 4
    while t <= t_b:
        l = t - t_a + l_a
        c0, c1, c2 = C0[b, l], C1[b, l], C2[b, l]
        o = t // m
        p = (t - o * m) * n_col + o + c_off
        f = FR[p:p + n]
        for j in range(n):
            s = ss[j]
            jv[j] = min(jv[j], c0 + s * (c1 + s * c2) + f[j])
        t += 1


@njit(cache=True, fastmath=True, boundscheck=False)
def _lattice_min_quadratic(Jv, i0, i1, blk_w, blk_lo, blk_hi, tmin, m, C0, C1, C2, s_i, t_a, t_b, FR, n_col, c_min):
    """``Jv[i] = min(Jv[i], min_t C0 + s_i (C1 + s_i C2) + FR[r, i + o - c_min])`` over the levels
    ``t = o m + r`` in ``t_a[i - i0] .. t_b[i - i0]`` of each state ``i0..i1`` (tables ``[b, t - tmin]``
    of the state's block ``b``).  Per run of consecutive states of a block, the levels every state
    of the run admits (the core, nearly all: the ranges move little within a block) go unmasked
    through :func:`_quadratic_run`; the few at either side, admitted by some states only, state by
    state.  ``fastmath`` is safe: no NaN enters (``FR`` holds inf, never NaN)."""
    for b in range(i0 // blk_w, i1 // blk_w + 1):
        ia, ib = max(i0, b * blk_w), min(i1, (b + 1) * blk_w - 1)
        ra = ia
        while ra <= ib:
            # a run ra..rb of consecutive states with levels (a state without any is left alone)
            if t_b[ra - i0] < t_a[ra - i0]:
                ra += 1
                continue
            rb = ra
            core_lo, core_hi = t_a[ra - i0], t_b[ra - i0]
            while rb + 1 <= ib and t_b[rb + 1 - i0] >= t_a[rb + 1 - i0]:
                rb += 1
                core_lo = max(core_lo, t_a[rb - i0])
                core_hi = min(core_hi, t_b[rb - i0])
            if core_hi >= core_lo:
                _quadratic_run(Jv[ra:rb + 1], s_i[ra:rb + 1], rb - ra + 1, C0, C1, C2, b, core_lo - tmin, core_lo,
                               core_hi, m, FR, n_col, ra - c_min)
            for i in range(ra, rb + 1):
                ta, tb = t_a[i - i0], t_b[i - i0]
                s = s_i[i]
                best = Jv[i]
                for t in range(ta, min(tb, core_lo - 1) + 1):
                    o = t // m
                    l = t - tmin
                    best = min(best, C0[b, l] + s * (C1[b, l] + s * C2[b, l]) + FR[(t - o * m) * n_col + o - c_min + i])
                for t in range(max(ta, core_hi + 1, core_lo), tb + 1):
                    o = t // m
                    l = t - tmin
                    best = min(best, C0[b, l] + s * (C1[b, l] + s * C2[b, l]) + FR[(t - o * m) * n_col + o - c_min + i])
                Jv[i] = best
            ra = rb + 1


@njit(cache=True)
def _lerp_next(X, Jn, x0, h, i_first, i_last, b_lo, b_hi, Jl, Jh, tol):
    """:func:`_interp_aug` with its common case inlined: ``X`` between two inner grid nodes."""
    q = (X - x0) / h
    c = int(np.floor(q))
    if c >= i_first and c + 1 <= i_last:
        w = q - c
        if w == 0.0:
            return Jn[c]
        v = Jn[c] + w * (Jn[c + 1] - Jn[c])
        return v if np.isfinite(v) else np.inf
    return _interp_aug(X, Jn, x0, h, i_first, i_last, b_lo, b_hi, Jl, Jh, tol)


@njit(cache=True, fastmath=True)
def _state_increments(gd, k, n_g, gc, a_i, w_i, i0, i1, D):
    """``D[g, i]``: increment [%] of generic control ``g`` of step ``k`` at grid state ``i`` (linear
    between the anchor SOCs)."""
    for g in range(n_g):
        if not gc[k, g] < np.inf:
            continue
        for i in range(i0, i1 + 1):
            a = a_i[i]
            D[g, i] = gd[k, g, a] + w_i[i] * (gd[k, g, a + 1] - gd[k, g, a])


@njit(cache=True, fastmath=True)
def _level_ranges(D, i0, i1, dl, tmin, tmax, t_a, t_b):
    """Each state's lattice levels: those between the increments of the engine-on range ends
    (generic controls 1 and 2), clipped to ``tmin .. tmax``."""
    for i in range(i0, i1 + 1):
        t_a[i - i0] = max(int(np.ceil(D[1, i] / dl - 1e-9)), tmin)
        t_b[i - i0] = min(int(np.floor(D[2, i] / dl + 1e-9)), tmax)


@njit(cache=True)
def _in_inner(X, x0, h, i_first, i_last):
    """State ``X`` lies in a cell of two inner grid nodes."""
    c = int(np.floor((X - x0) / h))
    return c >= i_first and c + 1 <= i_last


@njit(cache=True, fastmath={"nnan", "nsz", "contract"}, boundscheck=False)
def _lerp_min_run(Jv, Jn, xg, Dg, cg, x0, h, i_first, i_last, lo, hi):
    """``Jv[i] = min(Jv[i], cg + lerp(Jn, xg[i] + Dg[i]))`` for the states ``lo..hi``, all of whose
    next states are assumed in inner cells (inner ``Jn`` finite); returns False, before writing,
    if one is not."""
    ok = True
    for i in range(lo, hi + 1):
        c = int(np.floor((xg[i] + Dg[i] - x0) / h))
        ok = ok & (c >= i_first) & (c + 1 <= i_last)
    if not ok:
        return False
    for i in range(lo, hi + 1):
        q = (xg[i] + Dg[i] - x0) / h
        c = int(np.floor(q))
        w = q - c
        Jv[i] = min(Jv[i], cg + (Jn[c] + w * (Jn[c + 1] - Jn[c])))
    return True


@njit(cache=True, fastmath=True, boundscheck=False)
def _taylor_tables(k, tmin, blk_lo, blk_hi, n_blk, tt0, Pref, P1, P2, qk, ptrac, fq, dt, mt0, mtd, Mp, M1, M2,
                   C0, C1, C2):
    """Fuel cost [J] of the lattice levels ``blk_lo[b] .. blk_hi[b]`` of step ``k`` as a quadratic
    ``C0 + s (C1 + s C2)`` in the SOC offset ``s`` [%] from each block's reference state (stored at
    ``t - tmin``): the cost ``ψ(P_b)`` of terminal power ``P_b`` expanded to second order, with
    ``P_b(s) = Pref + P1 s + P2 s²`` (``P_M/G`` and its first two derivatives in the M/G electrical power
    looked up in the table ``(mt0, mtd, Mp, M1, M2)``, inline, so that the loop over the levels vectorizes)."""
    j_max = Mp.size - 2
    q, pt_k = qk[k], ptrac[k]
    f0, f1, f2 = fq[0], fq[1], fq[2]
    for b in range(n_blk):
        for t in range(blk_lo[b], blk_hi[b] + 1):
            j = t - tt0
            u = (Pref[b, j] - q - mt0) / mtd
            jj = min(max(int(np.floor(u)), 0), j_max)
            f = u - jj
            p = Mp[jj] + f * (Mp[jj + 1] - Mp[jj])
            d1 = M1[jj] + f * (M1[jj + 1] - M1[jj])
            d2 = M2[jj] + f * (M2[jj + 1] - M2[jj])
            pe = pt_k - p
            w = f0 + pe * (f1 + pe * f2)
            wp = f1 + 2.0 * f2 * pe
            g1 = -wp * d1 * dt                                   # dψ/dP_b
            g2 = 0.5 * (2.0 * f2 * d1 * d1 - wp * d2) * dt       # ½ d²ψ/dP_b²
            C0[b, t - tmin] = w * dt
            C1[b, t - tmin] = g1 * P1[b, j]
            C2[b, t - tmin] = g1 * P2[b, j] + g2 * P1[b, j] * P1[b, j]


@njit(cache=True)
def backward_pass(x0, h, hi_r, tol, JN, bN_lo, bN_hi, JN_lo, JN_hi,
                  ng, gc, gd, xa0, dxa, state_dep,
                  lat_mode, m, dl, t_lo, n_lat, cl,
                  tt0, t_span, blk_w, x_ref, Pref, P1, P2, qk, ptrac, fq, dt, mt0, mtd, Mp, M1, M2,
                  J_out, blo_out, bhi_out, Jlo_out, Jhi_out):
    """Backward pass over all steps; writes the cost-to-go of every step into the ``*_out`` arrays.

    Parameters (per step ``k``; arrays padded to the widest step)
    ----------
    x0, h, hi_r, tol : SOC grid start, spacing, end, and the feasibility tolerance [%].
    JN, bN_lo, bN_hi, JN_lo, JN_hi : terminal cost-to-go (grid values, boundary nodes, their values).
    ng : (n,) int, number of generic controls; gc : (n, G) their stage cost [J] (inf = inadmissible);
    gd : (n, G, A) their SOC increments [%] at ``A`` anchor SOCs ``xa0 + a dxa`` (``A = 1``: SOC-independent).
    state_dep : the boundary lines by fixed-point iteration (SOC-dependent increments).
    lat_mode : 0 no lattice; 1 lattice levels ``t_lo[k] .. t_lo[k] + n_lat[k] - 1`` with costs
        ``cl[k, l]`` (SOC-independent); 2 lattice levels between the increments of generic
        controls 1 and 2 at each state, with the physical pack's cost model:
        ``c(x, t) ≈ C0 + s (C1 + s C2)`` in the offset ``s = x - x_ref[b]`` of state ``x`` from
        the reference of its block ``b`` (``blk_w`` grid states): the fuel cost ``ψ(P_b)`` of the
        pack's terminal power at the lattice current of level ``t`` (``P_b = Pref + P1 s + P2 s²``,
        tables over ``t - tt0 < t_span``) expanded to second order, with ``ψ`` through the M/G
        inverse table ``(mt0, mtd, Mp, M1, M2)`` and the fuel quadratic ``fq``.

    Returns
    -------
    -1 when done, else the step ``k`` at which no SOC can reach the terminal set.
    """
    n = gc.shape[0]
    n_s = JN.size
    n_a = gd.shape[2]
    J_out[n, :] = JN
    blo_out[n], bhi_out[n], Jlo_out[n], Jhi_out[n] = bN_lo, bN_hi, JN_lo, JN_hi
    n_blk = Pref.shape[0]
    C0 = np.empty((n_blk, t_span))
    C1 = np.empty((n_blk, t_span))
    C2 = np.empty((n_blk, t_span))
    # per-state anchor cells and the states' SOC
    xg = x0 + h * np.arange(n_s)
    a_i = np.zeros(n_s, np.int64)
    w_i = np.zeros(n_s)
    for i in range(n_s):
        a_i[i], w_i[i] = _anchor(xg[i], xa0, dxa, n_a)
    pad_t = 0
    if lat_mode == 1:
        for k in range(n):
            pad_t = max(pad_t, abs(t_lo[k]), abs(t_lo[k] + n_lat[k]))
    elif lat_mode == 2:
        pad_t = max(abs(tt0), abs(tt0 + t_span))
    F = np.empty((n_s + 2) * m + 2 * pad_t + 2)
    FR = np.empty((m, n_s + 2 * (pad_t // m) + 8))
    s_i = np.empty(n_s)
    for i in range(n_s):
        s_i[i] = xg[i] - x_ref[min(i // blk_w, x_ref.size - 1)]
    blk_lo = np.empty(n_blk, np.int64)
    blk_hi = np.empty(n_blk, np.int64)
    t_a = np.empty(n_s + 2, np.int64)
    t_b = np.empty(n_s + 2, np.int64)
    Jv = np.empty(n_s)
    D = np.zeros((gd.shape[1], n_s))
    for k in range(n - 1, -1, -1):
        Jn = J_out[k + 1]
        b_lo_n, b_hi_n, Jl_n, Jh_n = blo_out[k + 1], bhi_out[k + 1], Jlo_out[k + 1], Jhi_out[k + 1]
        i_first, i_last = _inside(x0, h, n_s, b_lo_n, b_hi_n, tol)
        # ---- boundary lines
        if not state_dep:
            dmax, dmin = -np.inf, np.inf
            for g in range(ng[k]):
                if gc[k, g] < np.inf:
                    d = gd[k, g, 0]
                    dmax = max(dmax, d)
                    dmin = min(dmin, d)
            b_lo = max(x0, b_lo_n - dmax)
            b_hi = min(hi_r, b_hi_n - dmin)
        else:
            b = b_lo_n
            for _ in range(6):
                a, w = _anchor(b, xa0, dxa, n_a)
                dmax = -np.inf
                for g in range(ng[k]):
                    if gc[k, g] < np.inf:
                        dmax = max(dmax, _gd(gd, k, g, a, w, n_a))
                b = b_lo_n - dmax
            b_lo = max(x0, b)
            b = b_hi_n
            for _ in range(6):
                a, w = _anchor(b, xa0, dxa, n_a)
                dmin = np.inf
                for g in range(ng[k]):
                    if gc[k, g] < np.inf:
                        dmin = min(dmin, _gd(gd, k, g, a, w, n_a))
                b = b_hi_n - dmin
            b_hi = min(hi_r, b)
        if b_lo > b_hi + tol:
            return k
        # ---- states to evaluate: the grid points within one cell of [b_lo, b_hi]
        i0, i1 = _inside(x0, h, n_s, b_lo, b_hi, tol)
        i0 = max(i0 - 1, 0)
        i1 = min(i1 + 1, n_s - 1)
        Jv[:] = np.inf
        if n_a > 1:
            _state_increments(gd, k, ng[k], gc, a_i, w_i, i0, i1, D)
        # ---- lattice: fine table of the next cost-to-go and the step's level range
        tmin, tmax = 0, -1
        if lat_mode == 1 and n_lat[k] > 0:
            tmin, tmax = t_lo[k], t_lo[k] + n_lat[k] - 1
        elif lat_mode == 2 and gc[k, 1] < np.inf:
            lo_d, hi_d = np.inf, -np.inf
            for a in range(n_a):
                lo_d = min(lo_d, gd[k, 1, a])
                hi_d = max(hi_d, gd[k, 2, a])
            tmin = max(int(np.ceil(lo_d / dl - 1e-9)) - 1, tt0)
            tmax = min(int(np.floor(hi_d / dl + 1e-9)) + 1, tt0 + t_span - 1)
            if tmax >= tmin:
                # each state's admissible levels, and the union over each block (where its tables are needed)
                blk_lo[:] = tmax + 1
                blk_hi[:] = tmin - 1
                _level_ranges(D, i0, i1, dl, tmin, tmax, t_a, t_b)
                for i in range(i0, i1 + 3):
                    if i <= i1:
                        ta, tb, bi = t_a[i - i0], t_b[i - i0], i // blk_w
                    else:                                   # the two boundary nodes
                        xs = b_lo if i == i1 + 1 else b_hi
                        a, w = _anchor(xs, xa0, dxa, n_a)
                        bi = min(max(int(round((xs - x0) / h)), 0), n_s - 1) // blk_w
                        ta = max(int(np.ceil(_gd(gd, k, 1, a, w, n_a) / dl - 1e-9)), tmin)
                        tb = min(int(np.floor(_gd(gd, k, 2, a, w, n_a) / dl + 1e-9)), tmax)
                        t_a[i - i0], t_b[i - i0] = ta, tb
                    if tb >= ta:
                        blk_lo[bi] = min(blk_lo[bi], ta)
                        blk_hi[bi] = max(blk_hi[bi], tb)
                _taylor_tables(k, tmin, blk_lo, blk_hi, n_blk, tt0, Pref, P1, P2, qk, ptrac, fq, dt, mt0, mtd, Mp, M1,
                               M2, C0, C1, C2)
        p_min = i0 * m + tmin
        if tmax >= tmin:
            p_max = i1 * m + tmax
            # interior cells (both nodes inner): the lerp at the m sub-points; the rest exactly
            c_a = max(i_first, -((-p_min) // m))
            c_b = min(i_last - 1, p_max // m - 1)
            if c_b < c_a:
                c_a, c_b = 1, 0
            p_a = c_a * m if c_b >= c_a else p_max + 1
            p_b = (c_b + 1) * m - 1 if c_b >= c_a else p_max
            for p in range(p_min, min(p_a, p_max + 1)):
                F[p - p_min] = _interp_aug(x0 + p * dl, Jn, x0, h, i_first, i_last, b_lo_n, b_hi_n, Jl_n, Jh_n, tol)
            for c in range(c_a, c_b + 1):
                j0 = c * m - p_min
                ja, jb = Jn[c], Jn[c + 1]
                F[j0] = ja
                if ja < np.inf and jb < np.inf:
                    dj = jb - ja
                    for r in range(1, m):
                        F[j0 + r] = ja + (r / m) * dj
                else:
                    for r in range(1, m):
                        F[j0 + r] = np.inf
            for p in range(max(p_b + 1, p_min), p_max + 1):
                F[p - p_min] = _interp_aug(x0 + p * dl, Jn, x0, h, i_first, i_last, b_lo_n, b_hi_n, Jl_n, Jh_n, tol)
            # the same table by residue: FR[r, c - c_min] is fine point c m + r (contiguous in the state)
            c_min = p_min // m
            for c in range(c_min, p_max // m + 1):
                for r in range(m):
                    p = c * m + r
                    FR[r, c - c_min] = F[p - p_min] if p_min <= p <= p_max else np.inf
        # ---- generic controls
        if n_a == 1:
            for g in range(ng[k]):
                cg = gc[k, g]
                if not cg < np.inf:
                    continue
                d = gd[k, g, 0]
                q = d / h
                o = int(np.floor(q))
                w = q - o
                lo_fast = max(i0, i_first - o)
                hi_fast = min(i1, i_last - 1 - o)
                for i in range(i0, i1 + 1):
                    if lo_fast <= i <= hi_fast:
                        c = i + o
                        if w == 0.0:
                            v = Jn[c]
                        else:
                            v = Jn[c] + w * (Jn[c + 1] - Jn[c])
                        if not np.isfinite(v):
                            continue
                    else:
                        v = _interp_aug(xg[i] + d, Jn, x0, h, i_first, i_last, b_lo_n, b_hi_n, Jl_n, Jh_n, tol)
                    v += cg
                    if v < Jv[i]:
                        Jv[i] = v
        else:
            inner_finite = True
            for c in range(max(i_first, 0), i_last + 1):
                if not Jn[c] < np.inf:
                    inner_finite = False
            for g in range(ng[k]):
                cg = gc[k, g]
                if not cg < np.inf:
                    continue
                lo_f, hi_f = i1 + 1, i1                     # no vectorized run: every state exactly below
                if inner_finite:
                    # states whose next state lies in an inner cell: a contiguous run (the next state
                    # is increasing in the state, |dΔ/dx| << 1), evaluated by a vectorized lerp; the
                    # states before and after it below, exactly
                    lo_f, hi_f = i0, i1
                    while lo_f <= i1 and not _in_inner(xg[lo_f] + D[g, lo_f], x0, h, i_first, i_last):
                        lo_f += 1
                    while hi_f >= lo_f and not _in_inner(xg[hi_f] + D[g, hi_f], x0, h, i_first, i_last):
                        hi_f -= 1
                    if hi_f >= lo_f and not _lerp_min_run(Jv, Jn, xg, D[g], cg, x0, h, i_first, i_last, lo_f, hi_f):
                        lo_f, hi_f = i1 + 1, i1             # not one run after all: every state exactly
                for i in range(i0, i1 + 1):
                    if lo_f <= i <= hi_f:
                        continue
                    X = xg[i] + D[g, i]
                    q = (X - x0) / h
                    c = int(np.floor(q))
                    if c >= i_first and c + 1 <= i_last:
                        w = q - c
                        v = Jn[c] + w * (Jn[c + 1] - Jn[c]) if w != 0.0 else Jn[c]
                        if not np.isfinite(v):
                            continue
                    else:
                        v = _interp_aug(X, Jn, x0, h, i_first, i_last, b_lo_n, b_hi_n, Jl_n, Jh_n, tol)
                    v += cg
                    if v < Jv[i]:
                        Jv[i] = v
        # ---- lattice controls at the grid states
        if tmax >= tmin:
            if lat_mode == 1:
                _lattice_min(Jv, i0, i1, cl[k], n_lat[k], t_lo[k], m, FR.ravel(), FR.shape[1], c_min)
            else:
                _lattice_min_quadratic(Jv, i0, i1, blk_w, blk_lo, blk_hi, tmin, m, C0, C1, C2, s_i, t_a, t_b,
                                       FR.ravel(), FR.shape[1], c_min)
        for i in range(n_s):
            J_out[k, i] = Jv[i] if Jv[i] < UNREACHABLE else np.inf
        # ---- the two boundary nodes: the same minimization at b_lo and b_hi
        for side in range(2):
            xb = b_lo if side == 0 else b_hi
            a, w = _anchor(xb, xa0, dxa, n_a)
            best = np.inf
            for g in range(ng[k]):
                cg = gc[k, g]
                if not cg < np.inf:
                    continue
                d = _gd(gd, k, g, a, w, n_a)
                v = cg + _interp_aug(xb + d, Jn, x0, h, i_first, i_last, b_lo_n, b_hi_n, Jl_n, Jh_n, tol)
                if v < best:
                    best = v
            if lat_mode == 1 and tmax >= tmin:
                for l in range(n_lat[k]):
                    v = cl[k, l] + _interp_aug(xb + (t_lo[k] + l) * dl, Jn, x0, h, i_first, i_last, b_lo_n, b_hi_n,
                                               Jl_n, Jh_n, tol)
                    if v < best:
                        best = v
            elif lat_mode == 2 and tmax >= tmin:
                ta, tb = t_a[i1 + 1 + side - i0], t_b[i1 + 1 + side - i0]
                bi = min(max(int(round((xb - x0) / h)), 0), n_s - 1) // blk_w
                sb = xb - x_ref[bi]
                for t in range(ta, tb + 1):
                    l = t - tmin
                    v = C0[bi, l] + sb * (C1[bi, l] + sb * C2[bi, l]) \
                        + _interp_aug(xb + t * dl, Jn, x0, h, i_first, i_last, b_lo_n, b_hi_n, Jl_n, Jh_n, tol)
                    if v < best:
                        best = v
            if side == 0:
                Jlo_out[k] = best
            else:
                Jhi_out[k] = best
        blo_out[k], bhi_out[k] = b_lo, b_hi
    return -1


@njit(cache=True)
def forward_hull(soc0, dmin, dmax, x0, hi_r):
    """SOC interval reachable from ``soc0`` [%] after each step (the grid range clips it):
    ``f_lo(k+1) = max(f_lo(k) + dmin(k), x0)``, ``f_hi(k+1) = min(f_hi(k) + dmax(k), hi_r)``."""
    n = dmin.size
    f_lo, f_hi = np.empty(n + 1), np.empty(n + 1)
    f_lo[0] = f_hi[0] = soc0
    for k in range(n):
        f_lo[k + 1] = max(f_lo[k] + dmin[k], x0)
        f_hi[k + 1] = min(f_hi[k] + dmax[k], hi_r)
    return f_lo, f_hi


# ------------------------------------------------------------------------------- inputs (NumPy)
def fuel_quadratic(engine) -> np.ndarray:
    """Coefficients ``(f0, f1, f2)`` of the engine-on fuel power ``f0 + f1 P + f2 P²`` [W]
    (evaluated from :func:`hevptm.formulations.powertrain.engine_fuel_power_w`, not re-typed)."""
    p0 = 1e4
    f0 = float(pt.engine_fuel_power_w(0.0, engine))
    fp = float(pt.engine_fuel_power_w(p0, engine))
    fm = float(pt.engine_fuel_power_w(-p0, engine))
    return np.array([f0, (fp - fm) / (2 * p0), (fp + fm - 2 * f0) / (2 * p0 * p0)])


#: :func:`mg_inverse_table` of the motors seen so far, keyed by their parameters (a solve on the pack
#: would otherwise spend a third of its time at the coarse grids rebuilding the same table).
_MG_TABLES: dict = {}


def mg_inverse_table(motor, step_w: float = 2.0):
    """``P_M/G`` and its first two derivatives as functions of the M/G electrical power
    (:func:`hevptm.formulations.powertrain.motor_electric_power_w`, monotone) on a uniform grid of
    ``step_w`` [W]: ``(start_w, step_w, p_mg_w, dp_dpe, d2p_dpe2)`` (computed once per motor
    parameter set; the arrays are read-only)."""
    key = (repr(motor), float(step_w))
    if key not in _MG_TABLES:
        tab = _mg_inverse_table(motor, float(step_w))
        for a in tab[2:]:
            a.setflags(write=False)
        _MG_TABLES[key] = tab
    return _MG_TABLES[key]


def _mg_inverse_table(motor, step_w: float):
    span = 1.25 * max(motor.p_max_w, motor.p_regen_max_w)
    p = np.arange(-span, span + 0.5, 0.5)
    e = pt.motor_electric_power_w(p, motor)
    d1 = np.gradient(e, p)
    d2 = np.gradient(d1, p)
    pe = np.arange(e[0], e[-1], step_w)
    p_of = np.interp(pe, e, p)
    m1 = np.interp(p_of, p, d1)
    m2 = np.interp(p_of, p, d2)
    return float(pe[0]), float(step_w), p_of, 1.0 / m1, -m2 / m1**3


def run_backward(xg, hi_r, tol, terminal, ctl, control_grid, n_sub, plant, p_trac, p_ac, *,
                 block_pct: float = 5.0, anchor_pct: float = 1.0):
    """Prepare the inputs of :func:`backward_pass` from a control set and run it.

    Parameters
    ----------
    xg : array (n_s,)
        Uniform SOC grid [%].
    hi_r, tol : float
        Grid end [%], feasibility tolerance [%].
    terminal : tuple
        ``(J_N, b_lo, b_hi, J_lo, J_hi)`` of the last step.
    ctl : dict
        :func:`hevptm.solvers.dp_controls.control_set` of the steps (for the physical pack's lattice: its
        three generic columns, engine off and the engine-on range ends).
    control_grid : {"lattice", "pmg"}
    block_pct : float
        Width [%] of the blocks of grid states that share the expansion point of the physical
        pack's cost model.
    anchor_pct : float
        Spacing [%] of the anchor SOCs at which the physical pack's generic increments are
        tabulated (interpolated linearly in SOC between them).

    Returns
    -------
    (J (n + 1, n_s), b_lo, b_hi, J_lo, J_hi, status) — ``status`` is -1, or the step at which no
    grid SOC can reach the terminal set.
    """
    model = battery_model(plant)
    n = p_trac.size
    n_s = xg.size
    x0, h = float(xg[0]), float(xg[1] - xg[0])
    m = int(n_sub) if control_grid == "lattice" else 1
    dl = h / m
    fuel, dsoc, valid = ctl["fuel_j"], ctl["dsoc_pct"], ctl["valid"]
    z1, z2 = np.zeros(1), np.zeros((1, 1))
    zi = np.zeros(n, np.int64)
    phys = dict(tt0=0, t_span=1, blk_w=1, x_ref=z1, Pref=z2, P1=z2, P2=z2, qk=z1, ptrac=z1,
                fq=np.zeros(3), dt=1.0, mt0=0.0, mtd=1.0, Mp=np.zeros(2), M1=np.zeros(2), M2=np.zeros(2))
    xa0, dxa, state_dep = x0, 1.0, False
    if model.state_dependent:
        if control_grid != "lattice":
            raise ValueError("the compiled kernel takes the physical pack on the lattice control grid")
        lat_mode, t_lo, n_lat, cl = 2, zi, zi, z2
        n_gen = int(ctl["n_gen"])
        ng = np.full(n, n_gen, np.int64)
        gc = np.ascontiguousarray(fuel[:, :n_gen])
        n_a = max(int(np.ceil((hi_r - x0) / anchor_pct)) + 1, 2)
        xa = np.linspace(x0, hi_r, n_a)
        xa0, dxa, state_dep = float(xa[0]), float(xa[1] - xa[0]), True
        gd = model.soc_increment_from_terminal_pct(ctl["p_bat_w"][:, :n_gen, None], xa[None, None, :])
        gd = np.ascontiguousarray(np.where(valid[:, :n_gen, None], gd, 0.0))
        on = valid[:, 1]
        t_min = int(np.floor(gd[on, 1, :].min() / dl)) - 3 if on.any() else 0
        t_max = int(np.ceil(gd[on, 2, :].max() / dl)) + 3 if on.any() else 0
        t = np.arange(t_min, t_max + 1)
        i_t = model.current_for_increment_a(t * dl)[None, :]
        blk_w = max(int(round(block_pct / h)), 1)
        n_blk = -(-n_s // blk_w)
        start = np.arange(n_blk) * blk_w
        width = np.minimum(blk_w, n_s - start)
        x_ref = x0 + h * (start + 0.5 * (width - 1))
        # terminal power at the block references and its quadratic in the SOC offset (central differences)
        ds = max(0.5 * h * blk_w, 1e-3)
        p_ref, p_up, p_dn = (model.terminal_power_from_current_w(i_t, (x_ref + o)[:, None]) for o in (0.0, ds, -ds))
        e_tab = mg_inverse_table(plant.motor)
        phys = dict(tt0=t_min, t_span=t.size, blk_w=blk_w, x_ref=x_ref, Pref=np.ascontiguousarray(p_ref),
                    P1=np.ascontiguousarray((p_up - p_dn) / (2 * ds)),
                    P2=np.ascontiguousarray((p_up + p_dn - 2 * p_ref) / (2 * ds * ds)),
                    # the terminal power of a zero M/G command: A/C + auxiliary load + the M/G's idle draw
                    qk=model.terminal_power_w(0.0, p_ac) - pt.motor_electric_power_w(0.0, plant.motor),
                    ptrac=p_trac, fq=fuel_quadratic(plant.engine), dt=float(plant.battery.dt_s),
                    mt0=e_tab[0], mtd=e_tab[1], Mp=e_tab[2], M1=e_tab[3], M2=e_tab[4])
    elif control_grid == "lattice":
        n_gen = int(ctl["n_gen"])
        lat_mode, t_lo, n_lat = 1, ctl["t_lo"].astype(np.int64), ctl["n_lat"].astype(np.int64)
        cl = np.ascontiguousarray(fuel[:, n_gen:]) if fuel.shape[1] > n_gen else np.zeros((n, 1))
        ng = np.full(n, n_gen, np.int64)
        gc = np.ascontiguousarray(fuel[:, :n_gen])
        gd = np.ascontiguousarray(dsoc[:, :n_gen, None])
    else:
        lat_mode, t_lo, n_lat, cl = 0, zi, zi, z2
        ng = np.full(n, fuel.shape[1], np.int64)
        gc = np.ascontiguousarray(fuel)
        gd = np.ascontiguousarray(dsoc[:, :, None])
    J = np.empty((n + 1, n_s))
    b_lo, b_hi, J_lo, J_hi = np.empty(n + 1), np.empty(n + 1), np.empty(n + 1), np.empty(n + 1)
    JN, bN_lo, bN_hi, JN_lo, JN_hi = terminal
    status = backward_pass(x0, h, float(hi_r), float(tol), np.asarray(JN, float), float(bN_lo), float(bN_hi),
                           float(JN_lo), float(JN_hi), ng, gc, gd, xa0, dxa, state_dep, lat_mode, m, dl, t_lo, n_lat, cl,
                           phys["tt0"], phys["t_span"], phys["blk_w"], phys["x_ref"], phys["Pref"], phys["P1"], phys["P2"],
                           phys["qk"], phys["ptrac"], phys["fq"], phys["dt"], phys["mt0"],
                           phys["mtd"], phys["Mp"], phys["M1"], phys["M2"], J, b_lo, b_hi, J_lo, J_hi)
    return J, b_lo, b_hi, J_lo, J_hi, int(status)
