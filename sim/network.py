"""A user's SUMO network for the corridor study: the eco route, its signals and geometry, and its grade.

``hevptm corridor --net NET.net.xml --routes ROUTES.rou.xml --eco-route "E1 E2 ..."`` (or
``--eco-from E1 --eco-to En``) runs the corridor study on any SUMO network with fixed-time signals.
:func:`read_eco_route` reads what the study needs from the network (``sumolib``): the route's edges
(given, or SUMO's shortest path between two edges), the signals on it with their program type,
stop-bar positions, approach lanes, lane counts, lengths and speed limits, and the elevation of its
lane shapes.  :func:`network_files` adds the eco vehicles' type and route to the user's demand (a
small route file in the network cache) and returns the :class:`~hevptm.sim.corridor_network.CorridorFiles`
a simulation loads.

A network the study cannot use is refused with a :class:`NetworkError` (one line naming the option
and what is missing): a file that is not a network or route file, an eco route whose edges do not
exist or do not connect, no signal on the route, a signal whose program is not fixed-time
(``static``).  The distance to the first stop bar is checked against the stopping distance by the
study (:func:`hevptm.studies.corridor_config.check_inputs`), which knows the driving limits.

Grade
-----
The elevation ``z`` of the eco route is read from its lanes' shapes (``x,y,z`` points; a network
without z is flat): lane 0 of every edge and the junction-internal lane between two edges, placed
along the route at their lengths (SUMO's route distance).  It is sampled every 1 m (linear between
shape points) and smoothed by a centred moving average over ``grade_window_m``
(``data/corridor/network.yaml``; the window shrinks at the route's ends).  :meth:`EcoRoute.grade_pct`
gives the grade of every step of a trace from the smoothed elevation at its positions, the chord
``100 (z(s[k+1]) - z(s[k])) / (s[k+1] - s[k])``, so the grade work over a trip is ``m g`` times its
smoothed rise.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumolib

from hevptm.formulations.params import Validated, build_section, data_path, param, read_param_file

from .corridor_network import CORRIDOR_DIR, ROUTES_FILE, CorridorFiles, TrafficError, cached_text_file, check_xml

__all__ = ["NETWORK_PARAMS_FILE", "ECO_ROUTE_ID", "ECO_TYPE_ID", "NetworkError", "NetworkParams", "RouteSignal",
           "EcoRoute", "load_network_params", "read_eco_route", "network_files", "jam_spacing_m"]

#: Settings of the network study (inside the ``hevptm.data`` package).
NETWORK_PARAMS_FILE = "corridor/network.yaml"
#: Ids of the eco vehicles' route and vehicle type added to a user's demand.
ECO_ROUTE_ID = "hevptm_eco"
ECO_TYPE_ID = "hevptm_eco"
#: The vehicle type the eco vehicles and their twins drive (copied from the built-in corridor's demand).
_CORRIDOR_ECO_TYPE = "eco"
#: Signal program types that run a fixed-time plan.
_FIXED_TIME = ("static",)
#: Elevation sampling step along the route [m].
_SAMPLE_M = 1.0


class NetworkError(TrafficError):
    """A user's network, demand or eco route the study cannot use; the message is one line naming the option."""


@dataclass(frozen=True)
class NetworkParams(Validated):
    """Settings of the network study (``data/corridor/network.yaml``, section ``network``).

    Attributes
    ----------
    grade_window_m : float
        Moving-average window of the route's elevation before the grade is taken [m], in [1, 1000].
    vtype_length_m, vtype_min_gap_m : float
        SUMO's default vehicle length and minimum gap, for a background type that gives none [m].
    """

    SECTION = "network"
    grade_window_m: float = param(1.0, 1000.0, "m")
    vtype_length_m: float = param(1.0, 30.0, "m")
    vtype_min_gap_m: float = param(0.0, 10.0, "m")


def load_network_params(path: str | Path | None = None) -> NetworkParams:
    """Read :class:`NetworkParams` (default ``data/corridor/network.yaml``)."""
    f = Path(path) if path else data_path(NETWORK_PARAMS_FILE)
    return build_section(NetworkParams, read_param_file(f).get(NetworkParams.SECTION), str(f))


@dataclass(frozen=True)
class RouteSignal:
    """A signal on the eco route, where the route crosses it.

    Attributes
    ----------
    tls_id : str
    program_type : str
        SUMO program type (``static`` for a fixed-time plan).
    approach_edge : str
        The route's edge ending at the stop bar.
    stop_bar_m : float
        Route distance of the stop bar from the start of the route [m].
    n_lanes : int
        Lanes of the approach edge [-].
    approach_length_m : float
        Length of the approach edge [m].
    speed_limit_mps : float
        Speed limit of the approach edge [m/s].
    """

    tls_id: str
    program_type: str
    approach_edge: str
    stop_bar_m: float
    n_lanes: int
    approach_length_m: float
    speed_limit_mps: float


@dataclass(frozen=True)
class EcoRoute:
    """The eco route on a user's network (:func:`read_eco_route`).

    Attributes
    ----------
    edges : tuple of str
    length_m : float
        Route distance from the start of the first edge to the end of the last [m].
    speed_limit_mps : float
        Highest speed limit along the route [m/s].
    entry_lanes : int
        Lanes of the first edge [-].
    signals : tuple of RouteSignal
        In route order.
    s_m, z_m : tuple of float
        The smoothed elevation profile: route distance [m] (every 1 m) and elevation [m].
    grade_window_m : float
        Its moving-average window [m].
    """

    edges: tuple
    length_m: float
    speed_limit_mps: float
    entry_lanes: int
    signals: tuple
    s_m: tuple
    z_m: tuple
    grade_window_m: float

    @property
    def has_grade(self) -> bool:
        """Whether the route's elevation varies."""
        return bool(np.ptp(self.z_m) > 0.0)

    def first_stop_bar_m(self) -> float:
        """Route distance of the first signal's stop bar [m]."""
        return self.signals[0].stop_bar_m

    def elevation_m(self, pos_m):
        """Smoothed elevation at route distances ``pos_m`` [m] (constant beyond the ends) [m]."""
        return np.interp(np.asarray(pos_m, dtype=float), self.s_m, self.z_m)

    def grade_pct(self, pos_m) -> np.ndarray:
        """Grade of every step of a trace at route positions ``pos_m`` [m]: the chord of the smoothed
        elevation to the next sample, or the slope at the position where the vehicle does not move
        (and for the last sample) [%] (module notes)."""
        s = np.asarray(pos_m, dtype=float)
        z = self.elevation_m(s)
        ds = np.append(np.diff(s), 0.0)
        dz = np.append(np.diff(z), 0.0)
        slope = np.gradient(np.asarray(self.z_m), np.asarray(self.s_m)) if len(self.s_m) > 1 else np.zeros(1)
        local = np.interp(s, self.s_m, slope) if len(self.s_m) > 1 else np.zeros_like(s)
        moving = ds > 1e-3
        return 100.0 * np.where(moving, dz / np.where(moving, ds, 1.0), local)


def _read_net(path: Path):
    check = _checked(path, "net", "--net")
    try:
        return sumolib.net.readNet(str(check), withInternal=True, withPrograms=True)
    except Exception as exc:  # sumolib raises assorted errors on foreign XML
        raise NetworkError(f"--net {path}: sumolib could not read the network ({type(exc).__name__}: {exc})") from exc


def _checked(path, root: str, option: str) -> Path:
    p = Path(path).expanduser()
    try:
        check_xml(p, root)
    except TrafficError as exc:
        raise NetworkError(f"{option} {exc}") from exc
    return p


def _route_edges(net, option_edges, eco_from, eco_to) -> list:
    if option_edges and (eco_from or eco_to):
        raise NetworkError("--eco-route: give the route's edges or --eco-from/--eco-to, not both")
    if option_edges:
        ids = option_edges.split() if isinstance(option_edges, str) else [str(e) for e in option_edges]
        unknown = [e for e in ids if not net.hasEdge(e)]
        if unknown:
            raise NetworkError(f"--eco-route: edge(s) {' '.join(unknown)} are not in the network")
        edges = [net.getEdge(e) for e in ids]
        for a, b in zip(edges, edges[1:]):
            if b not in a.getOutgoing():
                raise NetworkError(f"--eco-route: edge {b.getID()} does not follow {a.getID()} (no connection); "
                                   "the route does not exist")
        return edges
    if not (eco_from and eco_to):
        raise NetworkError("--net needs the eco route: --eco-route \"EDGE EDGE ...\" or --eco-from EDGE --eco-to EDGE")
    for opt, e in (("--eco-from", eco_from), ("--eco-to", eco_to)):
        if not net.hasEdge(e):
            raise NetworkError(f"{opt}: edge {e} is not in the network")
    path, _cost = net.getShortestPath(net.getEdge(eco_from), net.getEdge(eco_to), vClass="passenger")
    if not path:
        raise NetworkError(f"--eco-from/--eco-to: no route from edge {eco_from} to edge {eco_to} in the network")
    return list(path)


def _via_lane(a, b):
    """The junction-internal lane from edge ``a`` to edge ``b`` (None if the link has none)."""
    for c in a.getOutgoing()[b]:
        via = c.getViaLaneID()
        if via:
            return via
    return None


def _smoothed(s_m: np.ndarray, z_m: np.ndarray, window_m: float) -> np.ndarray:
    """Centred moving average over ``window_m`` of a profile sampled every :data:`_SAMPLE_M` (the window
    shrinks at the ends)."""
    half = int(round(0.5 * window_m / _SAMPLE_M))
    if half < 1 or len(z_m) < 3:
        return z_m.copy()
    c = np.concatenate(([0.0], np.cumsum(z_m)))
    i = np.arange(len(z_m))
    lo, hi = np.maximum(i - half, 0), np.minimum(i + half + 1, len(z_m))
    return (c[hi] - c[lo]) / (hi - lo)


def read_eco_route(net_file, eco_route=None, eco_from: str | None = None, eco_to: str | None = None,
                   params: NetworkParams | None = None) -> EcoRoute:
    """Read the eco route and what the study needs of it from a SUMO network.

    Parameters
    ----------
    net_file : path
        The ``.net.xml``.
    eco_route : str or sequence of str, optional
        The route's edges in order (``"E1 E2 ..."``).
    eco_from, eco_to : str, optional
        Instead of ``eco_route``: the first and last edge, joined by SUMO's shortest path (length).
    params : NetworkParams, optional
        Default :func:`load_network_params`.

    Raises
    ------
    NetworkError
        Not a network; unknown or unconnected edges; no signal on the route; a signal whose program
        is not fixed-time (names the signal and its type).
    """
    p = params if params is not None else load_network_params()
    net = _read_net(Path(net_file))
    edges = _route_edges(net, eco_route, eco_from, eco_to)
    s_pts, z_pts, signals = [], [], []
    s = 0.0
    for i, e in enumerate(edges):
        lane = e.getLanes()[0]
        shape = np.asarray(lane.getShape3D() if hasattr(lane, "getShape3D") else lane.getShape(True), dtype=float)
        seg = np.hypot(np.diff(shape[:, 0]), np.diff(shape[:, 1]))
        along = np.concatenate(([0.0], np.cumsum(seg)))
        scale = lane.getLength() / along[-1] if along[-1] > 0 else 0.0
        s_pts += list(s + along * scale)
        z_pts += list(shape[:, 2] if shape.shape[1] > 2 else np.zeros(len(shape)))
        s += lane.getLength()
        if i + 1 < len(edges):
            nxt = edges[i + 1]
            conns = e.getOutgoing()[nxt]
            tls = next((c.getTLSID() for c in conns if c.getTLSID()), "")
            if tls:
                programs = net.getTLS(tls).getPrograms()
                kinds = sorted({prog.getType() for prog in programs.values()}) or ["static"]
                bad = [k for k in kinds if k not in _FIXED_TIME]
                if bad:
                    raise NetworkError(f"--net: signal {tls} on the eco route runs a {bad[0]!r} program; the study "
                                       "needs fixed-time (static) signals")
                signals.append(RouteSignal(tls, kinds[0], e.getID(), round(s, 3), len(e.getLanes()),
                                           round(lane.getLength(), 3), float(e.getSpeed())))
            via = _via_lane(e, nxt)
            if via:
                s += net.getLane(via).getLength()
    if not signals:
        raise NetworkError(f"--eco-route: no signal on the eco route {edges[0].getID()} ... {edges[-1].getID()} "
                           f"({len(edges)} edges); the study needs at least one traffic light on it")
    s_pts, z_pts = np.asarray(s_pts), np.asarray(z_pts)
    order = np.argsort(s_pts, kind="stable")
    grid = np.arange(0.0, s + _SAMPLE_M, _SAMPLE_M)
    z = _smoothed(grid, np.interp(grid, s_pts[order], z_pts[order]), p.grade_window_m)
    return EcoRoute(edges=tuple(e.getID() for e in edges), length_m=round(s, 3),
                    speed_limit_mps=max(float(e.getSpeed()) for e in edges), entry_lanes=len(edges[0].getLanes()),
                    signals=tuple(signals), s_m=tuple(np.round(grid, 3)), z_m=tuple(np.round(z, 4)),
                    grade_window_m=p.grade_window_m)


def jam_spacing_m(routes_file, params: NetworkParams | None = None) -> float:
    """Front-to-front spacing of stopped background vehicles from the demand's vehicle types [m]:
    the mean of ``length + minGap`` over the types defined (SUMO's defaults for a missing value, and
    SUMO's default type when the file defines none)."""
    p = params if params is not None else load_network_params()
    root = check_xml(Path(routes_file), "routes")
    spacing = [float(t.get("length", p.vtype_length_m)) + float(t.get("minGap", p.vtype_min_gap_m))
               for t in root.iter("vType")]
    return float(np.mean(spacing)) if spacing else p.vtype_length_m + p.vtype_min_gap_m


def _check_demand(routes: Path) -> None:
    root = check_xml(routes, "routes")
    kinds = ("flow", "trip", "vehicle")
    if not any(root.find(k) is not None for k in kinds):
        raise NetworkError(f"--routes {routes}: no background demand (<flow>, <trip> or <vehicle>)")
    taken = [t for t in ("vType", "route") if root.find(f"{t}[@id='{ECO_ROUTE_ID}']") is not None]
    if taken:
        raise NetworkError(f"--routes {routes}: the id {ECO_ROUTE_ID!r} of a <{taken[0]}> is reserved for the eco "
                           "vehicles; rename it")


def network_files(net_file, routes_file, route: EcoRoute, cache_dir: Path | str | None = None) -> CorridorFiles:
    """The files of a simulation on a user's network: the network, the user's demand and the eco
    vehicles' type and route (written once into the network cache, named by their content).

    Raises
    ------
    NetworkError
        The routes file is not a SUMO route file, holds no demand, or uses the eco vehicles' ids.
    """
    net = _checked(net_file, "net", "--net")
    routes = _checked(routes_file, "routes", "--routes")
    _check_demand(routes)
    eco_type = check_xml(CORRIDOR_DIR / ROUTES_FILE, "routes").find(f"vType[@id='{_CORRIDOR_ECO_TYPE}']")
    attrs = dict(eco_type.attrib, id=ECO_TYPE_ID)
    doc = ET.Element("routes")
    ET.SubElement(doc, "vType", attrs)
    ET.SubElement(doc, "route", {"id": ECO_ROUTE_ID, "edges": " ".join(route.edges)})
    out = cached_text_file(ET.tostring(doc, encoding="unicode") + "\n", "eco", ".rou.xml", cache_dir)
    return CorridorFiles(net.resolve(), routes.resolve(), eco_routes_file=out, eco_route=route)
