"""The corridor simulated in-process with SUMO's ``libsumo`` — the only module that imports it.

:class:`CorridorSimulation` runs the corridor's background traffic (network and demand from
:mod:`hevptm.sim.corridor_network`), inserts eco vehicles and their twins, follows commanded
speeds, and turns SUMO's state into the message records of :mod:`hevptm.formulations.queue`
(:class:`~hevptm.formulations.queue.BSM`, :class:`~hevptm.formulations.queue.SPaT`).

It also keeps the **stop-bar crossing log** (:meth:`CorridorSimulation.crossings`): every
vehicle that leaves a watched stop-bar lane into the junction is recorded with the time its
front bumper passed the stop bar and the signal it saw.  Crossings of eco vehicles, twins and the
vehicles ahead of them all come from this one log, so "a vehicle crossed" has one definition.

The records it takes and gives — a driver's settings, an eco vehicle's state, the gridlock
criteria and the errors of a failed run — are in :mod:`hevptm.sim.sumo_records` (importable from
here).  The module is one class, the libsumo session: its methods share the connection and the
per-vehicle book-keeping, so it stays whole (about 700 lines).

Units are SI throughout; every time is an absolute simulation time [s].
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import libsumo
import pandas as pd

from hevptm.formulations.queue import (
    BSM,
    LANE_CHANGES_OFF_VEH,
    QueueModelParams,
    QueuePrediction,
    SPaT,
    load_queue_params,
    predict_queue,
    spat_from_plan,
)
from hevptm.formulations.queue_errors import CROSSING_COLUMNS

from .corridor_network import (
    ECO_ROUTES,
    CorridorFileError,
    CorridorFiles,
    TrafficError,
    cached_text_file,
    check_xml,
    corridor_files,
    default_cache_dir,
    sumo_binary,
)
from .network import ECO_ROUTE_ID as NETWORK_ECO_ROUTE
from .network import ECO_TYPE_ID as NETWORK_ECO_TYPE
from .sumo_records import (
    CAR_FOLLOW_MODELS,
    DriverParams,
    EcoState,
    GridlockCriteria,
    GridlockError,
    SimulationTimeLimitError,
)

__all__ = [
    "GridlockError",
    "SimulationTimeLimitError",
    "CAR_FOLLOW_MODELS",
    "DriverParams",
    "EcoState",
    "GridlockCriteria",
    "CorridorSimulation",
]

#: Vehicle type of eco vehicles and their twins (defined in ``corridor.rou.xml``).
ECO_TYPE = "eco"
#: SUMO speed mode with every safety check on (safe speed, max accel/decel, right of way,
#: red lights): a commanded speed is an upper bound that SUMO may override.
SAFE_SPEED_MODE = 31
#: Lane-change mode 0: an eco vehicle keeps the lane it was released on.
NO_LANE_CHANGE_MODE = 0
#: Lane-change mode 1 (strategic changes only): on a user's network an eco route may turn, so an eco
#: vehicle (and its twin) changes lane where its route requires it and nowhere else.
STRATEGIC_LANE_CHANGE_MODE = 1
#: SUMO's turn-signal bits (``vehicle.getSignals``).
_BLINKER_RIGHT, _BLINKER_LEFT = 1, 2


@dataclass
class _EcoTrack:
    route_id: str
    lane: int
    depart_s: float
    driver: DriverParams | None = None
    inserted_s: float = math.nan
    arrived_s: float = math.nan
    cmd_mps: float | None = None
    last_speed: float = 0.0
    progress_pos: float = 0.0
    progress_t: float = math.nan
    rows: list = field(default_factory=list)


class CorridorSimulation:
    """The corridor simulated in-process with ``libsumo`` (one instance at a time).

    Use as a context manager::

        with CorridorSimulation(seed=1, max_time_s=900) as sim:
            sim.release_eco("eco0", depart_s=60.0, lane=0)
            sim.run_until(120.0)
            state = sim.eco_state("eco0")
            spat = sim.spat_for_vehicle("eco0")
            sim.command_speed("eco0", 10.0)

    Parameters
    ----------
    seed : int
        SUMO random seed (driver imperfection, speed factors, arrivals, route choice); the
        same seed gives identical trajectories, >= 0.
    max_time_s : float
        Hard cap on simulated time, the end of the simulation [s], > 0: stepping past it raises
        :class:`SimulationTimeLimitError`.
    step_s : float
        Simulation step [s], in (0, 1].
    demand_scale : float
        Multiplier of all background volumes (SUMO ``--scale``) [-], > 0.
    files : CorridorFiles, optional
        Network and routes; default :func:`~hevptm.sim.corridor_network.corridor_files`.
    gridlock : GridlockCriteria
        When the run is declared gridlocked.
    speed_tolerance_mps : float
        A commanded speed counts as overridden when the actual speed falls below what the
        command allows (within accel/decel limits) by more than this [m/s], > 0.
    watch_directions : tuple of str
        Directions (keys of ``ECO_ROUTES``) whose stop bars the crossing log watches.
    drivers : tuple of DriverParams
        The drivers :meth:`release_eco` will be given whose car-following model is not the eco type's
        Krauss (others may be listed too and are ignored): each gets a copy of the eco vehicle type
        with its model and parameters, loaded at :meth:`start` (a run with none loads nothing more).

    Notes
    -----
    libsumo runs one simulation per process: starting a second instance while one is open
    raises :class:`TrafficError`; after :meth:`close` a new one may start.
    """

    _active: "CorridorSimulation | None" = None

    def __init__(
        self,
        seed: int = 0,
        max_time_s: float = 3600.0,
        step_s: float = 0.1,
        demand_scale: float = 1.0,
        files: CorridorFiles | None = None,
        gridlock: GridlockCriteria = GridlockCriteria(),
        speed_tolerance_mps: float = 0.05,
        watch_directions: tuple[str, ...] = ("eb", "wb"),
        drivers: tuple[DriverParams, ...] = (),
    ):
        if isinstance(seed, bool) or int(seed) != seed or seed < 0:
            raise ValueError(f"seed must be an integer >= 0, got {seed!r}")
        if not max_time_s > 0:
            raise ValueError(f"max_time_s must be > 0 s, got {max_time_s}")
        if not 0 < step_s <= 1.0:
            raise ValueError(f"step_s must be in (0, 1] s, got {step_s}")
        if not demand_scale > 0:
            raise ValueError(f"demand_scale must be > 0, got {demand_scale}")
        if not speed_tolerance_mps > 0:
            raise ValueError(f"speed_tolerance_mps must be > 0 m/s, got {speed_tolerance_mps}")
        self.files = files if files is not None else corridor_files()
        net = self.files.on_network
        #: eco route id by direction (on a user's network: its one eco route, direction "eb")
        self.eco_routes = {"eb": NETWORK_ECO_ROUTE} if net else dict(ECO_ROUTES)
        self.eco_type = NETWORK_ECO_TYPE if net else ECO_TYPE
        self.lane_change_mode = STRATEGIC_LANE_CHANGE_MODE if net else NO_LANE_CHANGE_MODE
        unknown = set(watch_directions) - set(self.eco_routes)
        if unknown:
            raise ValueError(f"watch_directions must be among {sorted(self.eco_routes)}, got {sorted(unknown)}")
        self.seed = int(seed)
        self.max_time_s = float(max_time_s)
        self.step_s = float(step_s)
        self.demand_scale = float(demand_scale)
        self.gridlock = gridlock
        self.speed_tolerance_mps = float(speed_tolerance_mps)
        self.watch_directions = tuple(watch_directions)
        #: vehicle type of each driver with its own car-following model (written at start)
        self._driver_types = {d: f"{self.eco_type}_{d.model}_{i}" for i, d in enumerate(
            dict.fromkeys(d for d in drivers if d.model != "Krauss"))}
        self._traci = None
        self._eco: dict[str, _EcoTrack] = {}
        self._plans: dict[str, tuple[list[float], list[str]]] = {}
        self._teleports = 0
        self._next_check_s = 0.0
        self._bar_lanes: dict[str, tuple[str, set]] = {}     # stop-bar lane -> (tls, vehicles on it)
        self._via_link: dict[str, tuple[str, int]] = {}      # internal lane -> (tls, link index)
        self._out_link: dict[tuple[str, str], int] = {}      # (in lane, out edge) -> link index
        self._crossings: list[tuple] = []

    # -- lifecycle ---------------------------------------------------------------------------
    def start(self) -> "CorridorSimulation":
        """Load the network and demand and start SUMO.

        Raises
        ------
        CorridorFileError
            If the network or routes file is missing, malformed or rejected by SUMO, or the
            network has no traffic light.
        TrafficError
            If another simulation is already running in this process.
        """
        if CorridorSimulation._active is not None:
            raise TrafficError("a libsumo simulation is already running in this process; close it first")
        try:
            check_xml(self.files.net, "net")
        except CorridorFileError as exc:
            if self.files.net.parent == default_cache_dir() or self.files.net.name.startswith("corridor-"):
                raise CorridorFileError(self.files.net, f"{str(exc).split(': ', 1)[-1]}; the network cache "
                                                        f"{self.files.net.parent} may be deleted (set HEVPTM_CACHE_DIR to "
                                                        "move it): it is rebuilt from data/corridor") from exc
            raise
        check_xml(self.files.routes, "routes")
        route_files = [f for f in (self.files.routes, self.files.eco_routes_file) if f]
        if self._driver_types:
            route_files.append(self._driver_types_file(route_files))
        cmd = [
            sumo_binary("sumo"),
            "--net-file", str(self.files.net),
            "--route-files", ",".join(str(f) for f in route_files),
            "--step-length", f"{self.step_s}",
            "--seed", str(self.seed),
            "--scale", f"{self.demand_scale}",
            "--time-to-teleport", f"{self.gridlock.time_to_teleport_s}",
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--duration-log.disable", "true",
        ]
        try:
            libsumo.start(cmd)
        except libsumo.TraCIException as exc:
            try:
                libsumo.close()
            except libsumo.TraCIException:
                pass
            text = str(exc)
            suspect = self.files.routes if ("route" in text.lower() or "flow" in text.lower() or "vType" in text) \
                else self.files.net
            raise CorridorFileError(suspect, f"SUMO could not load {self.files.net.name} + {self.files.routes.name}: "
                                             f"{text}") from exc
        self._traci = libsumo
        CorridorSimulation._active = self
        if not libsumo.trafficlight.getIDList():
            self.close()
            raise CorridorFileError(self.files.net, "the network has no traffic light; the corridor needs at least one")
        self._next_check_s = self.gridlock.check_every_s
        self._watch_stop_bars()
        return self

    def _driver_types_file(self, route_files) -> Path:
        """A route file of the vehicle types of :attr:`_driver_types`: the eco type (found in ``route_files``)
        with each driver's car-following model and parameters (in the network cache, named by content)."""
        eco = next(t for f in route_files for t in check_xml(f, "routes").iter("vType") if t.get("id") == self.eco_type)
        doc = ET.Element("routes")
        for d, type_id in self._driver_types.items():
            attrs = {k: v for k, v in eco.attrib.items() if k != "sigma"}  # SUMO's IDM takes no sigma
            attrs.update(id=type_id, carFollowModel=d.model, tau=f"{d.tau_s:g}",
                         actionStepLength=f"{d.action_step_s:g}")
            attrs.update({k: f"{v:g}" for k, v in (("accel", d.accel_mps2), ("decel", d.decel_mps2), ("delta", d.delta))
                          if v is not None})
            ET.SubElement(doc, "vType", attrs)
        return cached_text_file(ET.tostring(doc, encoding="unicode") + "\n", "drivers", ".rou.xml")

    def close(self) -> None:
        """Stop SUMO (idempotent)."""
        if self._traci is not None:
            self._traci.close()
            self._traci = None
        if CorridorSimulation._active is self:
            CorridorSimulation._active = None

    def __enter__(self) -> "CorridorSimulation":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def _t(self):
        if self._traci is None:
            raise TrafficError("the simulation is not running; use it as a context manager or call start()")
        return self._traci

    @property
    def time_s(self) -> float:
        """Current simulation time [s]."""
        return round(self._t.simulation.getTime(), 6)

    # -- stepping ------------------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance ``n`` steps, recording eco trajectories and crossings, checking for gridlock.

        Raises
        ------
        SimulationTimeLimitError
            If the step would pass ``max_time_s``.
        GridlockError
            If a criterion of :class:`GridlockCriteria` is exceeded.
        """
        t = self._t
        for _ in range(int(n)):
            if self.time_s + self.step_s > self.max_time_s + 1e-9:
                raise SimulationTimeLimitError(
                    f"simulated time would exceed the cap max_time_s={self.max_time_s:.1f} s"
                )
            t.simulationStep()
            self._after_step()

    def run_until(self, t_s: float) -> None:
        """Step until the simulation time reaches ``t_s`` [s] (``t_s <= max_time_s``)."""
        if t_s > self.max_time_s + 1e-9:
            raise SimulationTimeLimitError(f"t_s={t_s:.1f} s exceeds the cap max_time_s={self.max_time_s:.1f} s")
        n = int(round((t_s - self.time_s) / self.step_s))
        self.step(max(n, 0))

    def _after_step(self) -> None:
        t = self._t
        now = self.time_s
        self._teleports += t.simulation.getStartingTeleportNumber()
        for vid in t.simulation.getDepartedIDList():
            track = self._eco.get(vid)
            if track is not None:
                track.inserted_s = now
                track.progress_t = now
                t.vehicle.setSpeedMode(vid, SAFE_SPEED_MODE)
                t.vehicle.setLaneChangeMode(vid, self.lane_change_mode)
                if track.driver is not None:
                    t.vehicle.setImperfection(vid, track.driver.sigma)
                    t.vehicle.setActionStepLength(vid, track.driver.action_step_s, True)
                    t.vehicle.setTau(vid, track.driver.tau_s)
                    if track.driver.accel_mps2 is not None:
                        t.vehicle.setAccel(vid, track.driver.accel_mps2)
                    if track.driver.decel_mps2 is not None:
                        t.vehicle.setDecel(vid, track.driver.decel_mps2)
        for vid in t.simulation.getArrivedIDList():
            track = self._eco.get(vid)
            if track is not None:
                track.arrived_s = now
        self._log_crossings(now)
        for vid, track in self._eco.items():
            if math.isnan(track.inserted_s):
                if now - track.depart_s > self.gridlock.eco_stall_s:
                    raise GridlockError(
                        f"eco vehicle {vid!r} released at {track.depart_s:.1f} s could not enter the "
                        f"corridor within eco_stall_s={self.gridlock.eco_stall_s:.0f} s: the corridor is gridlocked"
                    )
                continue
            if not math.isnan(track.arrived_s):
                continue
            self._record_eco(vid, track, now)
        if now >= self._next_check_s:
            self._next_check_s = now + self.gridlock.check_every_s
            pending = len(t.simulation.getPendingVehicles())
            if self._teleports > self.gridlock.max_teleports:
                raise GridlockError(
                    f"{self._teleports} vehicles teleported by {now:.1f} s (max_teleports="
                    f"{self.gridlock.max_teleports}): the corridor is gridlocked"
                )
            if pending > self.gridlock.max_pending:
                raise GridlockError(
                    f"{pending} vehicles wait for insertion at {now:.1f} s (max_pending="
                    f"{self.gridlock.max_pending}): demand exceeds the corridor's capacity"
                )

    def _record_eco(self, vid: str, track: _EcoTrack, now: float) -> None:
        t = self._t
        v = t.vehicle.getSpeed(vid)
        pos = t.vehicle.getDistance(vid)
        override = False
        if track.cmd_mps is not None and track.rows:
            dt = self.step_s
            accel = t.vehicle.getAccel(vid)
            decel = t.vehicle.getDecel(vid)
            allowed = min(max(track.cmd_mps, track.last_speed - decel * dt), track.last_speed + accel * dt)
            override = v < allowed - self.speed_tolerance_mps
        track.rows.append(
            (now, pos, v, math.nan if track.cmd_mps is None else track.cmd_mps, override, t.vehicle.getLaneID(vid))
        )
        track.last_speed = v
        if pos - track.progress_pos > 1.0:
            track.progress_pos, track.progress_t = pos, now
        elif now - track.progress_t > self.gridlock.eco_stall_s:
            raise GridlockError(
                f"eco vehicle {vid!r} advanced less than 1 m in eco_stall_s="
                f"{self.gridlock.eco_stall_s:.0f} s (since {track.progress_t:.1f} s): the corridor is gridlocked"
            )

    # -- stop-bar crossing log -------------------------------------------------------------------
    def _watch_stop_bars(self) -> None:
        """Index the stop-bar lanes of the watched eco routes and the links leaving them."""
        t = self._t
        route_edges = set()
        for d in self.watch_directions:
            route_edges.update(t.route.getEdges(self.eco_routes[d]))
        for tls in t.trafficlight.getIDList():
            for k, links in enumerate(t.trafficlight.getControlledLinks(tls)):
                for in_lane, out_lane, via in links:
                    if in_lane.rsplit("_", 1)[0] not in route_edges:
                        continue
                    self._bar_lanes.setdefault(in_lane, (tls, set()))
                    if via:
                        self._via_link[via] = (tls, k)
                    self._out_link[(in_lane, out_lane.rsplit("_", 1)[0])] = k

    def _log_crossings(self, now: float) -> None:
        t = self._t
        for lane, (tls, before) in self._bar_lanes.items():
            on = set(t.lane.getLastStepVehicleIDs(lane))
            for vid in before - on:
                try:
                    new_lane = t.vehicle.getLaneID(vid)
                except libsumo.TraCIException:
                    continue  # arrived or teleported
                if not new_lane or new_lane.rsplit("_", 1)[0] == lane.rsplit("_", 1)[0]:
                    continue  # changed lane on the same edge
                if new_lane in self._via_link:
                    link = self._via_link[new_lane][1]
                else:
                    link = self._out_link.get((lane, new_lane.rsplit("_", 1)[0]), -1)
                v = t.vehicle.getSpeed(vid)
                past = t.vehicle.getLanePosition(vid) if new_lane.startswith(":") else self.step_s * v
                t_cross = max(now - past / max(v, 0.1), now - self.step_s)
                state = t.trafficlight.getRedYellowGreenState(tls)
                self._crossings.append((vid, tls, lane, int(link), round(t_cross, 3), v,
                                        state[link] if 0 <= link < len(state) else "?"))
            before.clear()
            before.update(on)

    def crossings(self, vehicle_ids=None) -> pd.DataFrame:
        """Stop-bar crossings so far (of all vehicles, or of ``vehicle_ids``), in time order.

        Returns
        -------
        pandas.DataFrame
            :data:`~hevptm.formulations.queue_errors.CROSSING_COLUMNS`: ``vehicle_id``, ``tls_id``,
            ``lane_id`` (the stop-bar lane left), ``link_index``, ``t_cross_s`` (front bumper at
            the stop bar, interpolated within the step) [s], ``v_cross_mps`` [m/s] and
            ``signal_state`` (the movement's signal character in the step of the crossing).
        """
        df = pd.DataFrame(self._crossings, columns=CROSSING_COLUMNS)
        if vehicle_ids is not None:
            df = df[df["vehicle_id"].isin(list(vehicle_ids))]
        return df.sort_values("t_cross_s", kind="stable").reset_index(drop=True)

    # -- eco vehicles --------------------------------------------------------------------------
    def release_eco(self, vehicle_id: str, depart_s: float, lane: int = 0, direction: str = "eb",
                    driver: DriverParams | None = None) -> None:
        """Schedule an eco vehicle (or a twin) on the arterial.

        Parameters
        ----------
        vehicle_id : str
            New, unique vehicle id.
        depart_s : float
            Release time [s], from the current time to the end of the simulation
            (``max_time_s``). SUMO delays insertion while the entry lane is blocked; the actual
            time is in :meth:`trajectory`.
        lane : int
            Entry lane, 0 (right) or 1 (left); the vehicle keeps it (lane-change mode 0).
        direction : str
            ``"eb"`` (west→east, the peak direction) or ``"wb"``.
        driver : DriverParams, optional
            Driver-model settings applied at insertion; default the ``eco`` vehicle type's
            (no imperfection). A driver whose car-following model is not Krauss drives its own
            vehicle type, so it must be among the simulation's ``drivers``.
        """
        if direction not in self.eco_routes:
            raise ValueError(f"direction must be one of {sorted(self.eco_routes)}, got {direction!r}")
        if not self.files.on_network and lane not in (0, 1):
            raise ValueError(f"lane must be 0 or 1 (two arterial lanes), got {lane!r}")
        if self.files.on_network and lane not in range(self.files.eco_route.entry_lanes):
            raise ValueError(f"lane must be in 0-{self.files.eco_route.entry_lanes - 1} (the lanes of the eco route's "
                             f"first edge), got {lane!r}")
        now = self.time_s
        if not math.isfinite(depart_s) or depart_s < now - 1e-9:
            raise ValueError(f"depart_s must be >= the current time {now:.1f} s, got {depart_s}")
        if depart_s >= self.max_time_s:
            raise ValueError(f"depart_s = {depart_s:g} s is at or after the end of the simulation "
                             f"(max_time_s = {self.max_time_s:g} s); release earlier or simulate longer")
        if vehicle_id in self._eco:
            raise ValueError(f"vehicle_id {vehicle_id!r} is already used")
        type_id = self.eco_type
        if driver is not None and driver.model != "Krauss":
            if driver not in self._driver_types:
                raise ValueError(f"driver with car_follow_model {driver.model} is not among the simulation's "
                                 "drivers (CorridorSimulation(drivers=...)): its vehicle type is loaded at start")
            type_id = self._driver_types[driver]
        self._t.vehicle.add(
            vehicle_id, self.eco_routes[direction], typeID=type_id, depart=f"{depart_s:.3f}",
            departLane=str(lane), departPos="base", departSpeed="max",
        )
        self._eco[vehicle_id] = _EcoTrack(self.eco_routes[direction], lane, float(depart_s), driver)

    def entry_lane(self, lane: int) -> int:
        """The entry lane a study's lane (0 or 1) stands for: itself on the built-in corridor, the nearest
        lane of the eco route's first edge on a user's network (which may have one lane)."""
        return min(int(lane), self.files.eco_route.entry_lanes - 1) if self.files.on_network else int(lane)

    def eco_ids(self) -> list[str]:
        """Ids of eco vehicles currently driving."""
        return [v for v, tr in self._eco.items() if not math.isnan(tr.inserted_s) and math.isnan(tr.arrived_s)]

    def has_arrived(self, vehicle_id: str) -> bool:
        """Whether the eco vehicle reached the end of its route."""
        return not math.isnan(self._track(vehicle_id).arrived_s)

    def _track(self, vehicle_id: str) -> _EcoTrack:
        try:
            return self._eco[vehicle_id]
        except KeyError:
            raise KeyError(f"{vehicle_id!r} is not an eco vehicle of this run (known: {sorted(self._eco)})") from None

    def _require_driving(self, vehicle_id: str) -> None:
        tr = self._track(vehicle_id)
        if math.isnan(tr.inserted_s):
            raise TrafficError(f"eco vehicle {vehicle_id!r} has not entered the network yet (release {tr.depart_s:.1f} s)")
        if not math.isnan(tr.arrived_s):
            raise TrafficError(f"eco vehicle {vehicle_id!r} left the network at {tr.arrived_s:.1f} s")

    def command_speed(self, vehicle_id: str, speed_mps: float | None) -> None:
        """Command an eco vehicle's speed, or hand it back to SUMO's driver with ``None``.

        The command is an upper bound: SUMO keeps its safety checks (speed mode 31) and
        applies the vehicle's acceleration limits, and drives slower when the leader or a red
        light requires it; such overrides are flagged in :meth:`trajectory`.

        Parameters
        ----------
        vehicle_id : str
        speed_mps : float or None
            Commanded speed [m/s], in [0, 40].
        """
        self._require_driving(vehicle_id)
        if speed_mps is not None and not 0.0 <= speed_mps <= 40.0:
            raise ValueError(f"speed_mps must be in [0, 40] m/s, got {speed_mps}")
        self._t.vehicle.setSpeed(vehicle_id, -1.0 if speed_mps is None else float(speed_mps))
        self._track(vehicle_id).cmd_mps = None if speed_mps is None else float(speed_mps)

    def eco_state(self, vehicle_id: str) -> EcoState:
        """Position, speed, speed limit and next signal of a driving eco vehicle."""
        self._require_driving(vehicle_id)
        v = self._t.vehicle
        nxt = v.getNextTLS(vehicle_id)
        tls, link, dist = (nxt[0][0], int(nxt[0][1]), float(nxt[0][2])) if nxt else (None, -1, math.inf)
        lane = v.getLaneID(vehicle_id)
        return EcoState(
            vehicle_id=vehicle_id,
            t_s=self.time_s,
            edge_id=v.getRoadID(vehicle_id),
            lane_id=lane,
            pos_route_m=v.getDistance(vehicle_id),
            speed_mps=v.getSpeed(vehicle_id),
            speed_limit_mps=float(self._t.lane.getMaxSpeed(lane)),
            tls_id=tls,
            link_index=link,
            dist_to_stop_m=dist,
        )

    def leader_gap_m(self, vehicle_id: str, look_ahead_m: float = 100.0) -> tuple[str | None, float, float]:
        """The vehicle ahead within ``look_ahead_m``: ``(id, gap [m], speed [m/s])``, or ``(None, inf, nan)``."""
        lead = self._t.vehicle.getLeader(vehicle_id, float(look_ahead_m))
        if not lead or not lead[0] or lead[1] > look_ahead_m:  # SUMO may report a leader further away
            return None, math.inf, math.nan
        return lead[0], float(lead[1]), float(self._t.vehicle.getSpeed(lead[0]))

    def trajectory(self, vehicle_id: str) -> pd.DataFrame:
        """Recorded trajectory of an eco vehicle, one row per step since insertion.

        Returns
        -------
        pandas.DataFrame
            Columns ``t_s`` [s], ``pos_m`` (distance driven along the route) [m], ``v_mps``
            [m/s], ``v_cmd_mps`` (commanded speed, NaN when SUMO drives) [m/s],
            ``override`` (SUMO drove slower than the command allowed) and ``lane_id``.
        """
        rows = self._track(vehicle_id).rows
        return pd.DataFrame(rows, columns=["t_s", "pos_m", "v_mps", "v_cmd_mps", "override", "lane_id"])

    # -- messages -----------------------------------------------------------------------------
    def _bsm(self, vid: str, now: float) -> BSM:
        v = self._t.vehicle
        nxt = v.getNextTLS(vid)
        x, y = v.getPosition(vid)
        sig = v.getSignals(vid)
        turn = 1 if sig & _BLINKER_LEFT else (-1 if sig & _BLINKER_RIGHT else 0)
        return BSM(
            vehicle_id=vid, t_s=now, edge_id=v.getRoadID(vid), lane_id=v.getLaneID(vid),
            lane_index=v.getLaneIndex(vid), lane_pos_m=v.getLanePosition(vid),
            dist_to_stop_m=float(nxt[0][2]) if nxt else math.inf, speed_mps=v.getSpeed(vid),
            accel_mps2=v.getAcceleration(vid), length_m=v.getLength(vid), x_m=x, y_m=y,
            next_tls_id=nxt[0][0] if nxt else None, turn_signal=turn,
        )

    def bsms(self, lane_id: str | None = None) -> list[BSM]:
        """BSMs of all vehicles in the network, or of those on one lane (ordered by position)."""
        now = self.time_s
        ids = self._t.vehicle.getIDList() if lane_id is None else self._t.lane.getLastStepVehicleIDs(lane_id)
        msgs = [self._bsm(v, now) for v in ids]
        return sorted(msgs, key=lambda m: (m.lane_id, m.lane_pos_m))

    def bsm_frame(self) -> pd.DataFrame:
        """BSMs of all vehicles as a frame (columns are the :class:`BSM` fields)."""
        return pd.DataFrame([m.__dict__ for m in self.bsms()], columns=list(BSM.__dataclass_fields__))

    def approach_lanes(self, vehicle_id: str) -> tuple[str, ...]:
        """Lanes the vehicle will drive up to the stop bar of its next light, current lane first.

        The arterial approaches consist of a two-lane link and a three-lane left-turn bay;
        this is the vehicle's lane on each, with the short junction-internal lane between them.
        Empty on a junction-internal lane or after the last light.
        """
        v = self._t.vehicle
        lane = v.getLaneID(vehicle_id)
        nxt = v.getNextTLS(vehicle_id)
        if lane.startswith(":") or not nxt:
            return ()
        tls = nxt[0][0]
        controlled = set(self._t.trafficlight.getControlledLanes(tls))
        seq = next((b[5] for b in v.getBestLanes(vehicle_id) if b[0] == lane), (lane,))
        path = []
        for ln in seq:
            if path:  # the junction-internal lane between two lanes of the approach (link to turn bay)
                via = next((lk[4] for lk in self._t.lane.getLinks(path[-1]) if lk[0] == ln and lk[4]), None)
                if via:
                    path.append(via)
            path.append(ln)
            if ln in controlled:
                break
        return tuple(path)

    def _through_lanes(self, vehicle_id: str, path: tuple[str, ...]) -> tuple[str, ...]:
        """The other lanes of the approach edges that lead to the vehicle's next route edge."""
        t = self._t
        bar = path[-1]
        route = t.vehicle.getRoute(vehicle_id)
        bar_edge = bar.rsplit("_", 1)[0]
        try:
            nxt_edge = route[route.index(bar_edge) + 1]
        except (ValueError, IndexError):
            return ()
        n = t.edge.getLaneNumber(bar_edge)
        through = {i for i in range(n)
                   if any(link[0].rsplit("_", 1)[0] == nxt_edge for link in t.lane.getLinks(f"{bar_edge}_{i}"))}
        out = []
        for ln in path:
            if ln.startswith(":"):
                continue
            edge, idx = ln.rsplit("_", 1)
            for i in through:
                if i != int(idx) and i < t.edge.getLaneNumber(edge):
                    out.append(f"{edge}_{i}")
        return tuple(out)

    def bsms_ahead(self, vehicle_id: str) -> list[BSM]:
        """BSMs of the vehicles ahead in the vehicle's lane up to its next stop bar.

        Ordered nearest the stop bar first; only vehicles on :meth:`approach_lanes`.
        """
        return self._bsms_on(vehicle_id, self.approach_lanes(vehicle_id))

    def bsms_adjacent(self, vehicle_id: str) -> list[BSM]:
        """BSMs of the vehicles ahead in the other through lanes of the approach (nearest first).

        Through lanes lead to the vehicle's next route edge after the light (an exclusive
        turn lane does not).
        """
        path = self.approach_lanes(vehicle_id)
        if not path:
            return []
        return self._bsms_on(vehicle_id, self._through_lanes(vehicle_id, path), own_lane_first=False)

    def _bsms_on(self, vehicle_id: str, lanes: tuple[str, ...], own_lane_first: bool = True) -> list[BSM]:
        if not lanes:
            return []
        now = self.time_s
        nxt = self._t.vehicle.getNextTLS(vehicle_id)
        own = float(nxt[0][2]) if nxt else math.inf
        out = []
        for lane in lanes:
            for vid in self._t.lane.getLastStepVehicleIDs(lane):
                if vid == vehicle_id:
                    continue
                m = self._bsm(vid, now)
                if m.dist_to_stop_m < own:
                    out.append(m)
        return sorted(out, key=lambda m: m.dist_to_stop_m)

    def signal_state(self, tls_id: str) -> str:
        """Current state string of a traffic light (one character per link)."""
        return self._t.trafficlight.getRedYellowGreenState(tls_id)

    def tls_ids(self) -> list[str]:
        """Ids of the corridor's traffic lights."""
        return sorted(self._t.trafficlight.getIDList())

    def signal_plan(self, tls_id: str) -> tuple[list[float], list[str]]:
        """Fixed-time plan of a light: phase durations [s] and state strings."""
        if tls_id not in self._plans:
            t = self._t.trafficlight
            program = t.getProgram(tls_id)
            logic = next(lg for lg in t.getAllProgramLogics(tls_id) if lg.programID == program)
            self._plans[tls_id] = ([p.duration for p in logic.phases], [p.state for p in logic.phases])
        return self._plans[tls_id]

    def spat(self, tls_id: str, link_index: int) -> SPaT:
        """SPaT of one movement of a light, from its fixed-time plan (see :func:`spat_from_plan`)."""
        t = self._t.trafficlight
        durations, states = self.signal_plan(tls_id)
        return spat_from_plan(
            durations, states, link_index, t.getPhase(tls_id), t.getNextSwitch(tls_id), self.time_s, tls_id
        )

    def spat_for_vehicle(self, vehicle_id: str) -> SPaT | None:
        """SPaT of the movement the vehicle will use at its next light (None after the last)."""
        nxt = self._t.vehicle.getNextTLS(vehicle_id)
        if not nxt:
            return None
        return self.spat(nxt[0][0], int(nxt[0][1]))

    def predict_queue(self, vehicle_id: str, params: QueueModelParams | None = None) -> QueuePrediction:
        """Queue prediction (:func:`~hevptm.formulations.queue.predict_queue`) at a vehicle's next light.

        The adjacent through lanes' BSMs are passed when the lane-change model is on
        (``params.lane_change_gain_veh`` below :data:`~hevptm.formulations.queue.LANE_CHANGES_OFF_VEH`).
        """
        p = params if params is not None else load_queue_params()
        v = self._t.vehicle
        nxt = v.getNextTLS(vehicle_id)
        if not nxt:
            raise TrafficError(f"vehicle {vehicle_id!r} has no traffic light ahead")
        dist, speed = float(nxt[0][2]), v.getSpeed(vehicle_id)
        if self.files.on_network:  # the free speed of this approach: the route's, scaled by its speed limit
            bar = self.approach_lanes(vehicle_id)
            limit = self._t.lane.getMaxSpeed(bar[-1]) if bar else self.files.eco_route.speed_limit_mps
            p = p.replace(free_speed_mps=p.free_speed_mps * limit / self.files.eco_route.speed_limit_mps)
        adjacent = self.bsms_adjacent(vehicle_id) if p.lane_change_gain_veh < LANE_CHANGES_OFF_VEH else []
        return predict_queue(self.time_s, dist, speed, self.bsms_ahead(vehicle_id), self.spat_for_vehicle(vehicle_id),
                             p, adjacent=adjacent)
