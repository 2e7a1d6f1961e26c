"""Loading vehicle models: a bundled name or a YAML path, plain or speed-scheduled."""

from __future__ import annotations

from pathlib import Path

from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource, read_yaml, validate
from ftsizing.model.configuration import configuration_from_data
from ftsizing.model.scheduled import ScheduledVehicle, scheduled_vehicle_from_data
from ftsizing.model.vehicle import Vehicle, VehicleSpec, vehicle_from_spec

__all__ = ["as_vehicle", "load_vehicle"]


def load_vehicle(name_or_path: str | Path) -> Vehicle | ScheduledVehicle:
    """Load and validate a vehicle model.

    Parameters
    ----------
    name_or_path : str or Path
        A bundled model name (``ftsizing models`` lists them) or a YAML path.

    Returns
    -------
    Vehicle or ScheduledVehicle
        A file with a ``schedule:`` section is a speed-scheduled vehicle (``nasa_lpc``).
        A file with a ``configuration:`` (multirotor, quadplane, fixed_wing) is a design:
        the vehicle is estimated at the file's first condition and ``vehicle.design``
        is its :class:`~ftsizing.model.configuration.Configuration`.

    Raises
    ------
    InputError
        Naming the file, the field and what was expected.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 33-43 (the effectiveness the model files give or the
    configurations estimate); Asper & Woolsey 2025, the allocation paper, the NASA Lift+Cruise of its
    study (``nasa_lpc``).

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> veh.name, veh.m, veh.authority_axes
    ('hybrid_fw_vtol', 10, ('X', 'L', 'M', 'N'))
    """
    path = find_resource(name_or_path, "models")
    data = read_yaml(path)
    if isinstance(data, dict) and "schedule" in data:
        return scheduled_vehicle_from_data(data, source=str(path))
    if isinstance(data, dict) and "configuration" in data:
        config = configuration_from_data(data, source=str(path))
        return config.at_condition(config.conditions[0])
    spec = validate(VehicleSpec, data, path)
    return vehicle_from_spec(spec, source=str(path))


def as_vehicle(vehicle) -> Vehicle:
    """A :class:`~ftsizing.model.vehicle.Vehicle`, loading it when given a model name or path."""
    if isinstance(vehicle, Vehicle):
        return vehicle
    if isinstance(vehicle, (str, Path)):
        return load_vehicle(vehicle)
    raise InputError(f"expected a Vehicle or a model name, got {type(vehicle).__name__}", field="vehicle")
