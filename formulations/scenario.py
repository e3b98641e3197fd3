"""The typed scenario of a run: plant, ambient, initial state, comfort band and controller settings.

Every value enters from ``data/`` once, here: :func:`load_scenario` reads the plant
(``prius.yaml``, ``cabin.yaml``, ``battery_ecm.yaml`` for the physical battery), the conditions of
the run (``scenario.yaml``) and the controller settings (``controllers.yaml``, ``ac_mpc.yaml``)
into one frozen :class:`Scenario`.  A study builds it once (with the user's overrides,
:meth:`Scenario.updated`) and passes it explicitly: to the controllers
(``ConstantSetpointAC.from_scenario(sc)``, ``RuleBasedSplit.from_scenario(sc)``,
``HMPCController.from_scenario(trace, sc)``), to the optimizers (``sc.plant``,
``sc.initial.soc_pct``) and to the simulator (``simulate(trace, ac, split, sc)``).  No controller,
optimizer or simulator reads a data file itself.

Example::

    sc = load_scenario(battery="physical").updated(t_amb_c=30.0, soc_pct=55.0)
    res = simulate(trace, ConstantSetpointAC.from_scenario(sc), RuleBasedSplit.from_scenario(sc), sc)
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, fields
from pathlib import Path

from .params import (
    ACBaselineParams,
    ACMPCParams,
    Ambient,
    ComfortParams,
    InitialState,
    ParameterError,
    PlantParams,
    RuleSplitParams,
    check_range,
    load_ac_mpc,
    load_controllers,
    load_plant,
    load_run_conditions,
    with_battery,
)
from .vehicles import load_vehicle

__all__ = ["Scenario", "ControllerSettings", "load_scenario", "Ambient", "InitialState", "ComfortParams"]


@dataclass(frozen=True)
class ControllerSettings:
    """Settings of the controllers: rule-based split, constant set-point PI gains, A/C MPC."""

    rule_split: RuleSplitParams
    ac_baseline: ACBaselineParams
    ac_mpc: ACMPCParams


#: Parameter sets whose fields :meth:`Scenario.updated` replaces by name: ``(attribute path, class)``.
_UPDATABLE = (("ambient", Ambient), ("initial", InitialState), ("comfort", ComfortParams),
              ("controllers.rule_split", RuleSplitParams), ("controllers.ac_baseline", ACBaselineParams),
              ("controllers.ac_mpc", ACMPCParams))


def _field_owners() -> dict[str, str]:
    owners: dict[str, str] = {}
    for path, cls in _UPDATABLE:
        for f in fields(cls):
            if f.name in owners:  # pragma: no cover - a guard on the parameter classes
                raise RuntimeError(f"field {f.name} is in both {owners[f.name]} and {path}")
            owners[f.name] = path
    return owners


_OWNERS = _field_owners()


@dataclass(frozen=True)
class Scenario:
    """Everything a run depends on besides its speed trace (see the module notes).

    Attributes
    ----------
    plant : PlantParams
        The plant, with its battery model (``plant.battery_model``).
    ambient : Ambient
        Ambient temperature [°C] and solar load [W].
    initial : InitialState
        SOC [%] and cabin states [°C] at the start; the SOC lies in the plant's SOC window.
    comfort : ComfortParams
        Set-point, comfort limits and the cool-down ramp of the upper limit.
    controllers : ControllerSettings
    """

    plant: PlantParams
    ambient: Ambient
    initial: InitialState
    comfort: ComfortParams
    controllers: ControllerSettings

    def __post_init__(self) -> None:
        bat = self.plant.battery
        check_range("initial_state.soc_pct", self.initial.soc_pct, bat.soc_min_pct, bat.soc_max_pct, "%")

    def replace(self, **changes) -> "Scenario":
        """A copy with whole parts replaced (``plant=...``, ``ambient=...``), validated."""
        return dataclasses.replace(self, **changes)

    def updated(self, **values) -> "Scenario":
        """A copy with single values replaced by name; ``None`` values are ignored (an option not given).

        Names are the fields of :class:`~hevptm.formulations.params.Ambient` (``t_amb_c``,
        ``q_solar_w``), :class:`~hevptm.formulations.params.InitialState` (``soc_pct``, ``t_cab_c``,
        ...), :class:`~hevptm.formulations.params.ComfortParams` (``t_sp_c``, ``t_ll_c``, ``t_ul_c``,
        ``cooldown_rate_c_per_s``) and of the controller settings (``h_long_s``, ``kp_per_k``, ...),
        plus ``battery`` (``"eq3"`` or ``"physical"``).  Every changed part is validated again.
        """
        values = {k: v for k, v in values.items() if v is not None}
        unknown = sorted(set(values) - set(_OWNERS) - {"battery"})
        if unknown:
            raise ParameterError(f"scenario: unknown value(s) {unknown}; known: battery, {', '.join(sorted(_OWNERS))}")
        sc = self
        if "battery" in values:
            sc = sc.replace(plant=with_battery(sc.plant, values.pop("battery")))
        by_part: dict[str, dict] = {}
        for name, val in values.items():
            by_part.setdefault(_OWNERS[name], {})[name] = val
        controllers = sc.controllers
        parts = {}
        for path, changes in by_part.items():
            if path.startswith("controllers."):
                attr = path.split(".", 1)[1]
                controllers = dataclasses.replace(controllers, **{attr: getattr(controllers, attr).replace(**changes)})
            else:
                parts[path] = getattr(sc, path).replace(**changes)
        return sc.replace(controllers=controllers, **parts)


def load_scenario(battery: str | None = None, *, vehicle_file: str | Path | None = None,
                  cabin_file: str | Path | None = None, scenario_file: str | Path | None = None,
                  controllers_file: str | Path | None = None, ac_mpc_file: str | Path | None = None,
                  vehicle: str | Path | None = None) -> Scenario:
    """Build the scenario from ``data/`` (each file replaceable; default the package's).

    Parameters
    ----------
    battery : {"eq3", "physical"} or None
        Battery model of the plant; ``None``: the vehicle's default (``eq3`` for the reference
        plant and the catalog's Prius, ``physical`` for any other ``vehicle``).
    vehicle_file, cabin_file : path, optional
        Plant files (default ``data/prius.yaml``, ``data/cabin.yaml``).
    vehicle : str or path, optional
        A FASTSim hybrid instead of ``vehicle_file``: a catalog name or a FASTSim file
        (:func:`hevptm.formulations.vehicles.load_vehicle`).
    scenario_file : path, optional
        Ambient, initial state and comfort band (default ``data/scenario.yaml``).
    controllers_file, ac_mpc_file : path, optional
        Controller settings (default ``data/controllers.yaml``, ``data/ac_mpc.yaml``).
    """
    if vehicle is not None and vehicle_file is not None:
        raise ParameterError("give a vehicle (--vehicle) or a vehicle_file, not both")
    plant = load_vehicle(vehicle, cabin_file).plant if vehicle is not None else load_plant(vehicle_file, cabin_file)
    plant = with_battery(plant, battery or plant.battery_model)
    ambient, initial, comfort = load_run_conditions(scenario_file)
    rule, ac = load_controllers(controllers_file)
    return Scenario(plant, ambient, initial, comfort, ControllerSettings(rule, ac, load_ac_mpc(ac_mpc_file)))
