"""Numerical settings of a run (not physics: none of these is a vehicle or track value; no
Exudyn): the solver's options (:mod:`.solver`), the step policy that chooses a case's step and
tolerance (:mod:`.step_policy`) and the step schedule of a run (:mod:`.step_schedule`)."""

from vehicle_models.settings.solver import (CONTACT_COUPLINGS, CONTACT_FUNCTIONS,
                                            ELEMENT_FUNCTIONS, INTEGRATORS,
                                            ROTATION_COORDINATES, SolverSettings)
from vehicle_models.settings.step_policy import (JOINT_DIP_STEP_S, PROFILE_COARSE_STEP_S,
                                                 PROFILE_NEWTON_TOLERANCE, PROFILE_STEP_S,
                                                 QUASI_STATIC_LONG_STEP_MAX_KMH,
                                                 QUASI_STATIC_LONG_STEP_S,
                                                 QUASI_STATIC_MAX_SPEED_KMH,
                                                 QUASI_STATIC_NEWTON_TOLERANCE,
                                                 QUASI_STATIC_STEP_S, case_step_policy)
from vehicle_models.settings.step_schedule import (GRID_TOLERANCE, SCHEDULE_AFTER_M,
                                                   SCHEDULE_BEFORE_M, SCHEDULE_MIN_COARSE_S,
                                                   alignment_kinks, dividing_step, on_grid,
                                                   run_to_end, step_schedule)

__all__ = ["CONTACT_COUPLINGS", "CONTACT_FUNCTIONS", "ELEMENT_FUNCTIONS", "GRID_TOLERANCE",
           "INTEGRATORS", "JOINT_DIP_STEP_S", "PROFILE_COARSE_STEP_S",
           "PROFILE_NEWTON_TOLERANCE", "PROFILE_STEP_S", "QUASI_STATIC_LONG_STEP_MAX_KMH",
           "QUASI_STATIC_LONG_STEP_S", "QUASI_STATIC_MAX_SPEED_KMH",
           "QUASI_STATIC_NEWTON_TOLERANCE", "QUASI_STATIC_STEP_S", "ROTATION_COORDINATES",
           "SCHEDULE_AFTER_M", "SCHEDULE_BEFORE_M", "SCHEDULE_MIN_COARSE_S", "SolverSettings",
           "alignment_kinks", "case_step_policy", "dividing_step", "on_grid", "run_to_end",
           "step_schedule"]
