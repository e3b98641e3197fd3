"""The records of a corridor simulation (:class:`hevptm.sim.sumo.CorridorSimulation`): the SUMO
driver settings of an inserted vehicle (:class:`DriverParams`, a section of
``data/corridor/study.yaml``), the state of an eco vehicle at one step (:class:`EcoState`), the
thresholds of a gridlock (:class:`GridlockCriteria`) and the errors of a run that fails.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hevptm.formulations.params import ParameterError, Validated, param

from .corridor_network import TrafficError

__all__ = ["GridlockError", "SimulationTimeLimitError", "CAR_FOLLOW_MODELS", "DriverParams", "EcoState", "GridlockCriteria"]

#: SUMO car-following models a driver may use (:class:`DriverParams`).
CAR_FOLLOW_MODELS = ("Krauss", "IDM")


class GridlockError(TrafficError):
    """The corridor stopped flowing (teleports, insertion backlog or a stalled eco vehicle)."""


class SimulationTimeLimitError(TrafficError):
    """A run tried to step past its hard cap on simulated time."""


@dataclass(frozen=True)
class DriverParams(Validated):
    """SUMO driver-model settings of an inserted vehicle, a section of ``data/corridor/study.yaml``
    (``twin_ideal``, ``twin_human``) or of ``data/corridor/twin_calibration.yaml`` (``twin_calibrated``).

    Attributes
    ----------
    car_follow_model : str or None
        SUMO car-following model: ``Krauss`` (the eco vehicle type's, also None: a Krauss driver
        accelerates at its maximum until it reaches its desired speed) or ``IDM`` (the Intelligent Driver Model, whose
        acceleration falls as the speed nears the desired one, ``accel (1 - (v/v0)^delta - (s*/s)^2)``;
        the vehicle then drives a copy of the eco type with ``carFollowModel="IDM"``). SUMO's IDM has
        no imperfection: ``sigma`` must be 0.
    delta : float or None
        IDM acceleration exponent [-], in [1, 10]; None: SUMO's default 4. Krauss: must be None.
    sigma : float
        Driver imperfection (random deceleration, "dawdling") [-], in [0, 1].
    action_step_s : float
        Action step length: how often the driver decides (SUMO's model of reaction time) [s],
        a multiple of the 0.1-s simulation step, in [0.1, 10].
    tau_s : float
        Desired time headway [s], in [0.01, 10].
    accel_mps2, decel_mps2 : float or None
        Maximum acceleration and comfortable deceleration of the car-following model [m/s²], in
        [0.01, 10]; None (a section may leave them out): the vehicle type's (``accel="2.6" decel="4.5"``).
    """

    SECTION = "driver"
    sigma: float = param(0.0, 1.0, "-", "driver imperfection")
    action_step_s: float = param(0.1, 10.0, "s", "action step length (reaction time)")
    tau_s: float = param(0.01, 10.0, "s", "desired time headway")
    accel_mps2: float | None = param(0.01, 10.0, "m/s^2", "maximum acceleration", default=None)
    decel_mps2: float | None = param(0.01, 10.0, "m/s^2", "comfortable deceleration", default=None)
    car_follow_model: str | None = field(default=None, metadata={"doc": "SUMO car-following model (None: Krauss)"})
    delta: float | None = param(1.0, 10.0, "-", "IDM acceleration exponent", default=None)

    @property
    def model(self) -> str:
        """The car-following model (``car_follow_model``, Krauss if None)."""
        return self.car_follow_model or "Krauss"

    def _check(self) -> None:
        if self.car_follow_model is not None and self.car_follow_model not in CAR_FOLLOW_MODELS:
            raise ParameterError(f"{self.field_label('car_follow_model')} must be one of {', '.join(CAR_FOLLOW_MODELS)}, "
                                 f"got {self.car_follow_model!r}")
        if self.model == "Krauss" and self.delta is not None:
            raise ParameterError(f"{self.field_label('delta')} applies to car_follow_model IDM only, got {self.delta!r} "
                                 "with Krauss")
        if self.model == "IDM" and self.sigma != 0.0:
            raise ParameterError(f"{self.field_label('sigma')} must be 0 with car_follow_model IDM (SUMO's IDM has no "
                                 f"imperfection), got {self.sigma!r}")


@dataclass(frozen=True)
class EcoState:
    """State of an eco vehicle at one step.

    Attributes
    ----------
    vehicle_id : str
    t_s : float
        Time [s].
    edge_id, lane_id : str
        Current edge and lane (internal junction lanes start with ``:``).
    pos_route_m : float
        Distance driven along the route since insertion [m].
    speed_mps : float
        Speed [m/s].
    speed_limit_mps : float
        Speed limit of the current lane [m/s].
    tls_id : str or None
        Next traffic light on the route (None after the last one).
    link_index : int
        Movement index at that light (-1 if none).
    dist_to_stop_m : float
        Distance from the front bumper to that light's stop bar [m] (inf if none).
    """

    vehicle_id: str
    t_s: float
    edge_id: str
    lane_id: str
    pos_route_m: float
    speed_mps: float
    speed_limit_mps: float
    tls_id: str | None
    link_index: int
    dist_to_stop_m: float

    @property
    def on_junction(self) -> bool:
        """Whether the vehicle is on a junction-internal lane."""
        return self.lane_id.startswith(":")


@dataclass(frozen=True)
class GridlockCriteria:
    """Thresholds that turn a jammed corridor into a :class:`GridlockError`.

    Attributes
    ----------
    max_teleports : int
        Vehicles SUMO may teleport (after ``time_to_teleport_s`` of standstill) before the
        run counts as gridlocked [-], >= 0.
    max_pending : int
        Vehicles that may wait for insertion at the network entries [-], >= 1.
    eco_stall_s : float
        An eco vehicle that is released but not inserted, or inserted but advances less than
        1 m, for this long is stalled [s], > 0. Must exceed a red time (~40 s here).
    time_to_teleport_s : float
        SUMO's ``--time-to-teleport``: standstill after which a blocked vehicle is
        teleported [s], > 0.
    check_every_s : float
        Period of the teleport/backlog check [s], > 0.
    """

    max_teleports: int = 3
    max_pending: int = 60
    eco_stall_s: float = 240.0
    time_to_teleport_s: float = 120.0
    check_every_s: float = 5.0

    def __post_init__(self):
        if self.max_teleports < 0:
            raise ValueError(f"max_teleports must be >= 0, got {self.max_teleports}")
        if self.max_pending < 1:
            raise ValueError(f"max_pending must be >= 1, got {self.max_pending}")
        for name in ("eco_stall_s", "time_to_teleport_s", "check_every_s"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0 s, got {getattr(self, name)}")
