"""The Exudyn multibody assembly of a vehicle: the model (:mod:`.model`,
:class:`VehicleModel`) and the parts it delegates to (:mod:`.bodies`, :mod:`.suspension`,
:mod:`.steering_and_tilt`, :mod:`.ground_forces`, :mod:`.pre_step`, :mod:`.solve`,
:mod:`.sensors`), the data of its initial state (:mod:`.state`), the track's moving windows
under the wheelsets (:mod:`.track_windows`, their connectors :mod:`.window_connectors`) and
the bodies' graphics (:mod:`.body_graphics`)."""

from vehicle_models.assembly.model import (RunState, VehicleModel, exudyn_console_off,
                                           on_sampling_grid)
from vehicle_models.assembly.state import BodyState, InitialState
from vehicle_models.errors import IncompatibleParameters

__all__ = ["BodyState", "IncompatibleParameters", "InitialState", "RunState", "VehicleModel",
           "exudyn_console_off", "on_sampling_grid"]
