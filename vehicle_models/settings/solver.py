"""Numerical settings of a simulation (not physics: none of these is a vehicle or track value):
:class:`SolverSettings` and the names its options accept."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

from vehicle_models.settings.step_schedule import _is_multiple, dividing_step

INTEGRATORS = ("generalized_alpha", "trapezoidal")
ROTATION_COORDINATES = ("tait_bryan", "rotation_vector", "euler_parameters")
CONTACT_FUNCTIONS = ("compiled", "python")
ELEMENT_FUNCTIONS = ("symbolic", "python")
CONTACT_COUPLINGS = ("generic", "connectors")


@dataclass(frozen=True)
class SolverSettings:
    """How the Exudyn model is integrated and sampled.

    Parameters
    ----------
    step_s : float
        Fixed time step [s]. :func:`studies.simulate` given neither a step nor a Newton
        tolerance chooses both from the case
        (:func:`~vehicle_models.settings.step_policy.case_step_policy`: 5 ms and 1e-3 for a
        smooth quasi-static case, 1.25 ms and 1e-4 with the profile contact, 1 ms and 1e-4
        over rail-joint dips, these defaults otherwise).
    integrator : str
        ``generalized_alpha`` (Exudyn's implicit generalized-alpha, default) or ``trapezoidal``
        (the same solver with spectral radius 1, no numerical damping).
    spectral_radius : float
        Numerical damping of generalized-alpha at infinite frequency [-], in [0, 1].
    output_step_s : float
        Sampling period of the recorded time series [s].
    newton_absolute_tolerance : float or None
        Absolute tolerance of the Newton iteration on the RMS residual [N per coordinate];
        None: 1e-6 on rigid ground (a vehicle in exact equilibrium, e.g. cylindrical wheels on
        straight track, leaves a round-off floor of 3.5e-8 that Exudyn's default 1e-10 never
        reaches), or 1e-4 for a track with seed 001 ``supports`` (the stiff
        guides of the track windows leave a round-off floor in the residual above 1e-10, and
        Newton then iterates to its limit at every step on smooth track: measured 9 Jacobian
        updates per 2 ms of simulated time; 1e-4 N is far below any force of the model).
    newton_relative_tolerance : float
        Relative tolerance of the Newton iteration [-].
    newton_jacobian_contractivity : float or None
        Exudyn's modified Newton keeps its Jacobian while each iteration reduces the residual
        at least by this factor [-], in (0, 1), and recomputes it otherwise
        (``newton.modifiedNewtonContractivity``). None: 0.1 on rigid ground, which keeps the
        Jacobian closer to the flange contact's state (measured on the reference case,
        docs/performance.md: 2.42 instead of 3.30 Newton iterations per 2 ms step, 14
        instead of 6 Jacobians in 20 s, 15 % less CPU time; on the profile contact,
        ``manchester_vehicle1`` on ``curve_R600_h150_1435`` at 120 km/h, 2.78 instead of
        4.88 iterations, 25 % less), and Exudyn's 0.5 for a track with seed 001
        ``supports``, whose Jacobian (the track windows' Python connectors) costs more than
        the iterations it saves (measured twice the CPU time with 0.1). Changes only the
        way to the solution, not its tolerance.
    speed_control_frequency_hz : float
        Natural frequency of the longitudinal spring that holds the running speed, for the
        whole vehicle mass [Hz] (a driver, not a suspension).
    speed_control_damping_ratio : float
        Damping ratio of that spring [-].
    derailment_lateral_m : float
        Lateral displacement of a wheelset beyond its flange clearance at which the run stops
        as derailed [m].
    derailment_length_m : float
        Length of track over which Y/Q may exceed Nadal's limit before the run is reported
        derailed [m] (checked after the run).
    contact_onset_m : float
        Length over which wheel-rail contacts (tread and flange) close smoothly from zero force
        [m]; a regularisation for Newton's method, shifting the elastic force by k*l/2.
    rotation_coordinates : str
        ``tait_bryan`` (default: wheelsets on Tait-Bryan xyz angles with the axle as the last
        axis, so that their equations do not depend on the spin angle and Newton's Jacobian
        stays valid as the wheels turn; the other bodies on rotation vectors; on a track whose
        heading leaves +-80 deg, where the middle angle becomes singular, and for a single
        wheelset, which no suspension holds, as ``rotation_vector``), ``rotation_vector`` (Lie-group rotation vector, three per body) or
        ``euler_parameters`` (four per body plus a constraint).
    contact_functions : str
        How the wheel-rail contact connectors evaluate :mod:`contact.wheelset`'s law:
        ``compiled`` (default: the whole connector traced once into one float function, its
        track frame fed by the PreStep function:
        :mod:`vehicle_models.machine_code.compiled_contact`) or ``python`` (a Python user
        function projecting the wheelset and calling
        :func:`contact.wheelset.wheelset_rail_forces` at every call, the reference). Tracks
        with seed 001 supports and the linearisation of
        :mod:`vehicle_models.linear.linearization` use ``python``. Recorded results are
        post-processed with the Python law either way. The two agree to rounding. (The law
        recorded with Exudyn's symbolic module, ``symbolic``, minutes per simulated second, is
        retired: issue 25; ``element_functions="symbolic"`` stays.)
    contact_coupling : str
        How the ``compiled`` contacts act on the wheelsets: ``generic`` (default: the contacts
        of all wheelsets in one Exudyn ``ObjectGenericODE2`` on the wheelsets' nodes, one
        machine-code call per evaluation from the nodes' coordinates,
        :func:`vehicle_models.machine_code.native_code.native_generalised`; Exudyn spends about 3.4
        us converting the arguments of each Python connector call, measured, and this is one call
        instead of one per wheelset) or ``connectors`` (one rigid-body spring-damper connector
        per wheelset, whose user function gets the joint quantities). ``generic`` needs the
        machine code, Tait-Bryan wheelsets and no imbalance; otherwise the connectors are used.
        The two agree to rounding (the same traced law on the same joint quantities,
        ``tests/vehicle_models/machine_code/test_compiled_contact.py``).
    element_functions : str
        How the other user-function connectors are evaluated (the nonlinear lateral secondary
        elements, the axlebox stops, the speed driver and the couplers,
        :mod:`vehicle_models.machine_code.element_functions`): ``symbolic`` (recorded once and
        evaluated in C++, default; Python where ``exudyn.symbolic`` is missing) or ``python``.
    machine_code : bool
        Run as machine code (numba, :mod:`vehicle_models.machine_code.native_code`; default True):
        the ``compiled`` contact connectors (cached on disk per parameter set), the PreStep's
        track ahead and profile table feed and the post-processing's frames along the path
        (one compile per machine). The post-processing's contact law runs on numpy arrays
        either way (:func:`contact.vectorised.row_function`). The first run of a new
        vehicle/track parameter set compiles for several seconds (about 5 s measured on a
        loaded machine), later runs and a sweep's other speeds load it; a study whose every
        case has parameters of its own (a Monte Carlo: ``tolerances``) runs faster with
        False. Without numba the Python functions run either way.
    progress : bool
        Print the simulated time to stderr while running.
    coarse_step_s : float or None
        A larger step [s] for the parts of a run away from the alignment's kinks (the
        ``step_s`` then serves the windows around them;
        :func:`~vehicle_models.settings.step_schedule.step_schedule`); None (default): ``step_s``
        throughout. The sampling period ``output_step_s`` must be a multiple of it.
    """

    step_s: float = 2.0e-3
    integrator: str = "generalized_alpha"
    spectral_radius: float = 0.8
    output_step_s: float = 0.01
    newton_relative_tolerance: float = 1.0e-4
    newton_jacobian_contractivity: float | None = None
    newton_absolute_tolerance: float | None = None
    speed_control_frequency_hz: float = 1.0
    speed_control_damping_ratio: float = 0.7
    derailment_lateral_m: float = 0.035
    derailment_length_m: float = 2.0
    contact_onset_m: float = 2.0e-5
    rotation_coordinates: str = "tait_bryan"
    contact_functions: str = "compiled"
    contact_coupling: str = "generic"
    element_functions: str = "symbolic"
    machine_code: bool = True
    progress: bool = False
    coarse_step_s: float | None = None

    def __post_init__(self) -> None:
        for name, choices in (("integrator", INTEGRATORS),
                              ("rotation_coordinates", ROTATION_COORDINATES),
                              ("element_functions", ELEMENT_FUNCTIONS),
                              ("contact_functions", CONTACT_FUNCTIONS),
                              ("contact_coupling", CONTACT_COUPLINGS)):
            value = getattr(self, name)
            if value not in choices:
                raise ValueError(f"solver {name}: expected one of {', '.join(choices)}, "
                                 f"got {value!r}")
        for name in ("step_s", "output_step_s", "newton_relative_tolerance",
                     "speed_control_frequency_hz", "derailment_lateral_m"):
            value = getattr(self, name)
            if not value > 0.0:
                raise ValueError(f"solver {name}: expected a positive number, got {value!r}")
        if self.newton_absolute_tolerance is not None and not self.newton_absolute_tolerance > 0.0:
            raise ValueError(f"solver newton_absolute_tolerance: expected a positive number or "
                             f"None, got {self.newton_absolute_tolerance!r}")
        if (self.newton_jacobian_contractivity is not None
                and not 0.0 < self.newton_jacobian_contractivity < 1.0):
            raise ValueError(f"solver newton_jacobian_contractivity: expected a number in "
                             f"(0, 1), got {self.newton_jacobian_contractivity!r}")
        if not 0.0 <= self.spectral_radius <= 1.0:
            raise ValueError(f"solver spectral_radius: expected a number in [0, 1], "
                             f"got {self.spectral_radius!r}")
        if self.output_step_s < self.step_s:
            raise ValueError(f"solver output_step_s ({self.output_step_s} s) must not be smaller "
                             f"than step_s ({self.step_s} s)")
        if not _is_multiple(self.output_step_s, self.step_s):
            raise ValueError(
                f"solver step_s ({self.step_s:g} s) must divide output_step_s "
                f"({self.output_step_s:g} s) a whole number of times: "
                f"{dividing_step(self.output_step_s, self.step_s):g} s would")
        if self.coarse_step_s is not None:
            if not self.coarse_step_s >= self.step_s:
                raise ValueError(f"solver coarse_step_s: expected None or a step not below "
                                 f"step_s ({self.step_s} s), got {self.coarse_step_s!r}")
            if not _is_multiple(self.output_step_s, self.coarse_step_s):
                raise ValueError(f"solver coarse_step_s ({self.coarse_step_s} s) must divide "
                                 f"output_step_s ({self.output_step_s} s) a whole number of "
                                 f"times")

    def as_dict(self) -> dict:
        """Plain dict of the settings (for summaries)."""
        return asdict(self)

    @classmethod
    def option_names(cls) -> tuple[str, ...]:
        """Names accepted as keyword options."""
        return tuple(f.name for f in fields(cls))
