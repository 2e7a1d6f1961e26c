"""The input schemas: the pydantic models that validate each kind of input file.

One class per file kind, under the name the kind is known by (its fields are
documented in docs/formats.md, generated from these classes by
:mod:`ftsizing.model.formats`):

* :class:`VehicleSpec`: a vehicle model (``models/*.yaml``);
* :class:`ScheduledSpec`: a speed-scheduled vehicle model (a model file with ``schedule:``);
* :class:`ConfigurationSpec`: a configuration model (a model file with ``configuration:``);
* :class:`ScenarioSpec`: a scenario (``scenarios/*.yaml``);
* :class:`RequiredSetSpec`: its ``required_set:`` section (per-axis requirements in
  physical units, :mod:`~ftsizing.model.required_sets`).

Each is defined beside the code that turns it into the objects the computations
use (:mod:`~ftsizing.model.vehicle`, :mod:`~ftsizing.model.scheduled`,
:mod:`~ftsizing.model.design_inputs`, :mod:`~ftsizing.model.scenario`); this
package is where a user finds them. ``Spec.model_validate(data)`` validates a
parsed file; :func:`ftsizing.io.resources.validate` does it with the error
messages of the loaders.
"""

from ftsizing.model.design_inputs import ConfigurationSpec
from ftsizing.model.required_sets import RequiredSetSpec
from ftsizing.model.scenario import ScenarioSpec
from ftsizing.model.scheduled import ScheduledSpec
from ftsizing.model.vehicle import VehicleSpec

__all__ = ["ConfigurationSpec", "RequiredSetSpec", "ScenarioSpec", "ScheduledSpec", "VehicleSpec"]
