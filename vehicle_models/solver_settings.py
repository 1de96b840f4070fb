"""Numerical settings of a simulation (not physics: none of these is a vehicle or track value)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields

INTEGRATORS = ("generalized_alpha", "trapezoidal")
ROTATION_COORDINATES = ("tait_bryan", "rotation_vector", "euler_parameters")
CONTACT_FUNCTIONS = ("compiled", "python", "symbolic")
ELEMENT_FUNCTIONS = ("symbolic", "python")
CONTACT_COUPLINGS = ("generic", "connectors")


@dataclass(frozen=True)
class SolverSettings:
    """How the Exudyn model is integrated and sampled.

    Parameters
    ----------
    step_s : float
        Fixed time step [s]. :func:`studies.simulate` given neither a step nor a Newton
        tolerance chooses both from the case (:func:`case_step_policy`: 5 ms and 1e-3 for a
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
        README section Speed: 2.42 instead of 3.30 Newton iterations per 2 ms step, 14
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
        track frame fed by the PreStep function: :mod:`vehicle_models.compiled_contact`),
        ``python`` (a Python user function projecting the wheelset and calling
        :func:`contact.wheelset.wheelset_rail_forces` at every call, the reference) or
        ``symbolic`` (the same law recorded once with Exudyn's symbolic module and evaluated in
        C++, its slowly varying inputs fed by the PreStep function:
        :mod:`vehicle_models.symbolic_contact`). Tracks with seed 001 supports and the
        linearisation of :mod:`vehicle_models.linearization` use ``python``; ``symbolic``
        falls back to ``python`` without ``exudyn.symbolic``. Recorded results are
        post-processed with the Python law either way. The three agree to rounding; the
        symbolic functions run slower (README, section Speed).
    contact_coupling : str
        How the ``compiled`` contacts act on the wheelsets: ``generic`` (default: the contacts
        of all wheelsets in one Exudyn ``ObjectGenericODE2`` on the wheelsets' nodes, one
        machine-code call per evaluation from the nodes' coordinates,
        :func:`vehicle_models.native_code.native_generalised`; Exudyn spends about 3.4 us
        converting the arguments of each Python connector call, measured, and this is one call
        instead of one per wheelset) or ``connectors`` (one rigid-body spring-damper connector
        per wheelset, whose user function gets the joint quantities). ``generic`` needs the
        machine code, Tait-Bryan wheelsets and no imbalance; otherwise the connectors are used.
        The two agree to rounding (the same traced law on the same joint quantities,
        ``tests/vehicle_models/test_compiled_contact.py``).
    element_functions : str
        How the other user-function connectors are evaluated (the nonlinear lateral secondary
        elements, the axlebox stops, the speed driver and the couplers,
        :mod:`vehicle_models.element_functions`): ``symbolic`` (recorded once and evaluated in
        C++, default; Python where ``exudyn.symbolic`` is missing) or ``python``.
    machine_code : bool
        Run as machine code (numba, :mod:`vehicle_models.native_code`; default True): the
        ``compiled`` contact connectors (cached on disk per parameter set), the PreStep's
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
        ``step_s`` then serves the windows around them; :func:`step_schedule`); None (default):
        ``step_s`` throughout. The sampling period ``output_step_s`` must be a multiple of it.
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


#: Step and Newton tolerance of a quasi-static case (:func:`case_step_policy`): the
#: ``curving`` study's settings [s, -].
QUASI_STATIC_STEP_S = 5.0e-3
QUASI_STATIC_NEWTON_TOLERANCE = 1.0e-3

#: Highest running speed [km/h] at which :func:`case_step_policy` takes the quasi-static
#: settings (the ``curving`` study's range, 40-140 km/h, over which they were validated).
QUASI_STATIC_MAX_SPEED_KMH = 140.0


#: Step of a quasi-static case up to :data:`QUASI_STATIC_LONG_STEP_MAX_KMH` [s] (when the
#: sampling period is a multiple of it; :func:`case_step_policy`).
QUASI_STATIC_LONG_STEP_S = 1.0e-2
#: Highest running speed [km/h] at which a quasi-static case takes
#: :data:`QUASI_STATIC_LONG_STEP_S` (validated at 40 and 60 km/h on R = 350 m and 650 m).
QUASI_STATIC_LONG_STEP_MAX_KMH = 60.0

#: Largest step of a run with the profile contact [s] (:func:`case_step_policy`).
PROFILE_STEP_S = 1.25e-3
#: Newton's relative tolerance of a run whose only dynamic property is the profile contact
#: [-] (:func:`case_step_policy`).
PROFILE_NEWTON_TOLERANCE = 1.0e-3
#: Largest step of a run over rail-joint dips (``periodic_dip`` irregularities) [s].
JOINT_DIP_STEP_S = 1.0e-3
#: Step of a profile-contact run away from the alignment's kinks [s] (:func:`step_schedule`;
#: :func:`case_step_policy` takes it when the profile contact is the case's only dynamic
#: property and the sampling period is a multiple of it).
PROFILE_COARSE_STEP_S = 2.5e-3
#: Track [m] before the leading wheelset reaches a kink of the alignment and after the
#: trailing one has left it over which :func:`step_schedule` keeps the fine step.
SCHEDULE_BEFORE_M = 5.0
SCHEDULE_AFTER_M = 60.0
#: Shortest stretch [s] run with the coarse step (a shorter one joins the fine windows: each
#: change of step restarts Exudyn's integrator).
SCHEDULE_MIN_COARSE_S = 0.5


def alignment_kinks(segments: list[dict]) -> list[float]:
    """Stations [m] at which the alignment's curvature or cant changes its law: the boundaries
    of the segments (``track.Alignment.segments_table()``) except between two straights; the
    first segment's start and the last one's end when they are not straight (the track
    continues as a level straight beyond both ends)."""
    kinks = []
    for before, after in zip(segments, segments[1:]):
        if not (before["type"] == "straight" and after["type"] == "straight"):
            kinks.append(float(after["start"]))
    if segments and segments[0]["type"] != "straight":
        kinks.insert(0, float(segments[0]["start"]))
    if segments and segments[-1]["type"] != "straight":
        kinks.append(float(segments[-1]["end"]))
    return kinks


def step_schedule(kinks_m, *, start_station_m: float, speed_mps: float, duration_s: float,
                  front_m: float, rear_m: float, step_s: float, coarse_step_s: float,
                  period_s: float, before_m: float = SCHEDULE_BEFORE_M,
                  after_m: float = SCHEDULE_AFTER_M,
                  min_coarse_s: float = SCHEDULE_MIN_COARSE_S) -> tuple:
    """Stretches of a run and their steps: ``step_s`` while a wheelset is near a kink of the
    alignment (the transients at curve entry and exit), ``coarse_step_s`` elsewhere.

    The car body's station is taken as ``start_station_m + speed_mps * t`` (the speed driver
    holds the speed within 0.5 %). A kink at station ``k`` asks for the fine step from
    ``before_m`` before the leading wheelset (``front_m`` ahead of the body centre) reaches it
    until the trailing one (``rear_m``, negative behind) is ``after_m`` past it. The window
    ends are rounded outwards to multiples of the sampling period ``period_s`` (so that every
    stretch samples on the same grid), windows that overlap are joined, and coarse stretches
    shorter than ``min_coarse_s`` join their neighbours.

    Parameters
    ----------
    kinks_m : sequence of float
        Stations of the kinks [m] (:func:`alignment_kinks`).
    start_station_m : float
        Station of the car body at t = 0 [m].
    speed_mps : float
        Running speed [m/s], positive.
    duration_s : float
        Simulated time [s].
    front_m, rear_m : float
        Positions of the leading and trailing wheelsets relative to the body centre [m].
    step_s, coarse_step_s : float
        The fine and the coarse step [s].
    period_s : float
        Sampling period [s], a multiple of both steps.

    Returns
    -------
    tuple of (float, float, float)
        ``(start, end, step)`` [s] of each stretch in order, covering ``[0, duration_s]``;
        one stretch with the fine step when nothing is coarse.
    """
    def on_grid(t: float, rounding) -> float:  # a sampling instant within the run
        return min(max(rounding(t / period_s) * period_s, 0.0), duration_s)

    windows = []
    for k in kinks_m:
        a = on_grid((k - front_m - before_m - start_station_m) / speed_mps, math.floor)
        b = on_grid((k - rear_m + after_m - start_station_m) / speed_mps, math.ceil)
        if b > a:
            windows.append([a, b])
    windows.sort()
    fine = []
    for a, b in windows:  # join overlapping windows and those closer than min_coarse_s
        if fine and a - fine[-1][1] < min_coarse_s:
            fine[-1][1] = max(fine[-1][1], b)
        else:
            fine.append([a, b])
    if fine and fine[0][0] < min_coarse_s:
        fine[0][0] = 0.0
    if fine and duration_s - fine[-1][1] < min_coarse_s:
        fine[-1][1] = duration_s
    stretches, t = [], 0.0
    for a, b in fine:
        if a > t:
            stretches.append((t, a, coarse_step_s))
        stretches.append((a, b, step_s))
        t = b
    if t < duration_s:
        stretches.append((t, duration_s, coarse_step_s))
    if all(step == step_s for *_, step in stretches) or not stretches:
        return ((0.0, duration_s, step_s),)
    return tuple(stretches)


#: Tolerance [-] on a time's ratio to the sampling period below which it counts as on the
#: sampling grid (:func:`on_grid`; 1e-8 s at a 10 ms period).
GRID_TOLERANCE = 1.0e-6


def on_grid(time_s: float, period_s: float) -> bool:
    """Whether ``time_s`` [s] is a multiple of the sampling period ``period_s`` [s] (to
    :data:`GRID_TOLERANCE` of a period)."""
    ticks = time_s / period_s
    return abs(ticks - round(ticks)) < GRID_TOLERANCE


def run_to_end(stretches, *, duration_s: float, period_s: float) -> tuple:
    """The stretches ``(start, end, step)`` [s] of a run, its last one made to end exactly at
    ``duration_s`` [s] in whole steps.

    Exudyn takes ``numberOfSteps`` equal steps over a solve and samples its sensors every
    sampling period from the solve's start, and always at its end. A last stretch whose
    length is no whole number of its steps would take steps of another size, which put its
    samples off the sampling grid; such a stretch is cut at the last sampling instant before
    the end, and a short tail runs from there to ``duration_s`` in equal steps not above the
    stretch's (the tail's end, the run's, is recorded). Every stretch but that tail starts
    and ends on the grid (:func:`step_schedule`'s boundaries are).

    Parameters
    ----------
    stretches : sequence of (float, float, float)
        ``(start, end, step)`` [s] covering ``[0, duration_s]`` in order.
    duration_s : float
        Simulated time [s], positive.
    period_s : float
        Sampling period [s], a multiple of every stretch's step.

    Returns
    -------
    tuple of (float, float, float)
        The stretches, covering ``[0, duration_s]`` without gap or overlap.
    """
    stretches = tuple(stretches)
    start, _, step = stretches[-1]
    if on_grid(duration_s - start, step):
        return stretches
    grid_end = math.floor(duration_s / period_s) * period_s
    head = stretches[:-1] + (((start, grid_end, step),) if grid_end > start else ())
    begin = max(start, grid_end)
    length = duration_s - begin
    tail_step = length / max(1, math.ceil(length / step - GRID_TOLERANCE))
    return head + ((begin, float(duration_s), tail_step),)


def dividing_step(period: float, largest_step: float) -> float:
    """The largest step [s] not above ``largest_step`` [s] that divides the sampling period
    ``period`` [s] a whole number of times (a period that is no multiple of the step samples
    at uneven times)."""
    return period / max(1, math.ceil(period / largest_step - 1e-9))


def _is_multiple(period: float, step: float) -> bool:
    ratio = period / step
    return ratio >= 1.0 - 1e-9 and abs(ratio - round(ratio)) < 1e-9


_SAMPLING_REASON = "output step not a multiple of the quasi-static step"


def case_step_policy(vehicle: dict, track: dict, *, speed_kmh: float,
                     initial_lateral_m: float, output_step_s: float | None = None,
                     centred_off_straight: bool = False) -> dict:
    """Time step and Newton tolerance chosen from the case, for a run given neither.

    A case with nothing that acts faster than the vehicle's quasi-static response to the
    alignment (the conical contact, no rail irregularities, no seed 001 track ``supports``,
    no wheel imbalance, no tilt controller and no steering linkage acting once per step, no
    initial lateral displacement to start hunting, no centred start on curved or canted
    track, whose first 0.04 s throw the leading wheelset onto its flange, a running speed up
    to
    :data:`QUASI_STATIC_MAX_SPEED_KMH`, a sampling period that is a multiple of the step)
    runs with the ``curving`` study's :data:`QUASI_STATIC_STEP_S` and
    :data:`QUASI_STATIC_NEWTON_TOLERANCE`, up to :data:`QUASI_STATIC_LONG_STEP_MAX_KMH` with
    :data:`QUASI_STATIC_LONG_STEP_S` when the sampling period is a multiple of it (the
    default's is); a case with the profile contact with
    :data:`PROFILE_STEP_S` or the largest step below it that divides the sampling period
    (1 ms for a 2 ms period) and Newton :data:`PROFILE_NEWTON_TOLERANCE` when the profile
    contact is its only dynamic property (the sampling aside; else 1e-4), and then
    :data:`PROFILE_COARSE_STEP_S` away from the alignment's kinks when the sampling period is
    a multiple of it (``coarse_step_s``, :func:`step_schedule`), a track with
    rail-joint dips likewise with
    :data:`JOINT_DIP_STEP_S` (the smaller of the two when both apply); any other with the
    :class:`SolverSettings` defaults (2 ms, or the largest step below it that divides the
    sampling period; 1e-4), which resolve the dynamic cases (hunting,
    the imbalance line at 200 km/h, the accelerations of the seed 001 track, the tilt
    controller's steps).

    Accuracy measured on the reference case (``uz_highspeed_2axle`` on ``curve_R350_h150``,
    100 km/h, 20 s) against a 1 ms / Newton 1e-6 run: the steady curving means of the
    leading wheelset's flange force, Y, Q, lateral displacement and yaw within 0.012 %, the
    peak flange force and Y/Q within 0.04 % (``benchmarks/reference_case.py``; the issue
    asks 0.1 % and 1 %); at 140 km/h the steady means within 0.006 %, the peak flange force
    within 0.03 % and the peak Y/Q (a transient) within 0.91 %. A 10 ms step kept the
    steady means too but moved that peak Y/Q by 3.6 % at 140 km/h and by 0.80 % at 100 km/h
    (runs to 3/4 of the circular curve), and over the whole track (the curve exit included)
    by 1.72 % at 80 km/h and 0.83 % at 70 km/h on R = 350 m; at 40 and 60 km/h on R = 350 m
    and 650 m over the whole track it kept the steady means within 0.003 %, the peak flange
    force within 0.05 % and the peak Y/Q within 0.27 %, hence 10 ms up to 60 km/h. The
    profile contact is
    not quasi-static in that sense: on ``manchester_vehicle1`` with S1002 / UIC60 on
    ``curve_R600_h150_1435`` at 120 km/h the same settings moved the steady flange force by
    0.14 % and its peak by 2.9 %. On that case, sampled at 2 ms or at the step
    (``benchmarks/step_accuracy.py --only profile``), the peak Y/Q is a short event at the
    curve exit: 2 ms kept the steady means within 0.04 % but moved the peak Y/Q by 1.38 %
    and its 2 m sliding mean (EN 14363) by 1.41 % (at 100 km/h 0.07 % and 0.32 %); 1.25 ms
    kept all within 0.69 % (the 2 m Y/Q within 0.08 %; at 100 km/h all within 0.10 %), and
    with Newton 1e-3 instead of 1e-4 within 0.57 % (2 m Y/Q 0.21 %; at 100 and 80 km/h all
    within 0.45 %, steady means within 0.01 %) for 1.92 instead of 2.53 Newton iterations
    per step (10 s at 120 km/h), for
    25-43 % more CPU time in the solver (``benchmarks/reference_case.py --only profile``,
    20 s: 9.1 s instead of 6.4-7.3 s on a loaded machine; 15-28 % more with the model build
    and post-processing); 2.5 ms moved the peak Y/Q by 1.17 % (2 m: 0.94 %), 3 ms by
    0.82 % (0.70 %), less than 2 ms did: the error does not fall steadily with the step
    there, so neither is taken; 4 ms moved the steady flange force by 0.12 % and the 2 m Y/Q
    by 2.0 %. With 2.5 ms away from the kinks (1.25 ms from 5 m before the leading wheelset
    reaches one until the trailing one is 60 m past it) the steady means stayed within
    0.03 %, the peak flange force within 0.41 %, the peak Y/Q within 0.70 % and their 2 m
    means within 0.40 % at 120 km/h (at 100 km/h all within 0.22 %, at 80 km/h within
    0.45 %), for 21-26 % less CPU time per run; the stretches' restarts, not the coarse
    step, move the peak Y/Q at 120 km/h (by 0.8 % against 1.25 ms throughout, the same with
    1.25 ms in every stretch). The dynamic cases' 2 ms, against the same reference
    (``benchmarks/step_accuracy.py``): the nonlinear critical speed of
    ``uz_highspeed_2axle`` on ``straight`` 328.47 against 328.27 km/h (bisection to
    0.25 km/h), the imbalance line at 200 km/h at the same frequency (18.6146 Hz) with its
    wheel-load amplitude within 0.16 % (0.17 % on the seed 001 supports) and its vertical
    acceleration within 0.81 %. Over rail-joint dips 1 mm deep (the benchmark's assumed
    joints) 2 ms kept the peak wheel load within 1.59 % for 1 m long dips at 60-160 km/h
    (both sampled at 2 ms; at 100 km/h a 0.25 ms run is 2.1 % below the 2 ms value) but
    moved it by 3.79 % for 0.5 m dips at 160 km/h (1.99 % at 130 km/h; 1.25 ms: 2.1 %);
    1 ms and Newton 1e-4 kept all six within 0.001 % of the reference, which a 0.25 ms run
    confirms within 0.45 % (0.5 m dips, 160 km/h), for 8-22 % more CPU time than 2 ms (1 m
    dips, 160 km/h, 10 s: 4.8-5.8 s instead of 4.5-4.8 s, whole run, loaded machine).

    Parameters
    ----------
    vehicle, track : dict
        Resolved parameter sets (:func:`studies.simulation.resolve_case`).
    speed_kmh : float
        Running speed [km/h].
    initial_lateral_m : float
        Initial lateral displacement of the wheelsets [m].
    output_step_s : float or None
        The run's sampling period [s] if given; one that is not a multiple of
        :data:`QUASI_STATIC_STEP_S` asks for the dynamic settings.
    centred_off_straight : bool
        Whether the run starts centred on the track (``initial_state="centred"``) while a
        wheelset or the car body stands on curved or canted track
        (:func:`vehicle_models.initial_state.starts_off_straight`).

    Returns
    -------
    dict
        ``step_s`` [s], ``newton_relative_tolerance`` [-], ``policy`` (``quasi_static`` or
        ``dynamic``) and ``reason`` (the first property that asks for the dynamic settings,
        or None); for a case whose only dynamic property is the profile contact, sampled at a
        multiple of :data:`PROFILE_COARSE_STEP_S`, also ``coarse_step_s``
        (:data:`PROFILE_COARSE_STEP_S`: :func:`step_schedule` away from the alignment's kinks).
    """
    ws = vehicle.get("wheelset", {})
    imbalance = ws.get("imbalance") or {}
    profiled = (ws.get("profile", "conical") != "conical"
                and (track.get("rail") or {}).get("profile", "none") not in (None, "none"))
    dips = any(item.get("type") == "periodic_dip" for item in track.get("irregularities") or ())
    reasons = (
        ("profile contact", profiled),
        ("rail-joint dips", dips),
        ("rail irregularities", bool(track.get("irregularities"))),
        ("track supports", bool(track.get("supports"))),
        ("wheel imbalance", imbalance.get("mass", 0.0) > 0.0),
        ("tilt controller", (vehicle.get("tilt") or {}).get("mode", "none") != "none"),
        ("steering linkage", (vehicle.get("steering") or {}).get("mode", "standard")
         != "standard"),
        ("initial lateral displacement", initial_lateral_m != 0.0),
        ("centred start off straight track", centred_off_straight),
        (f"speed above {QUASI_STATIC_MAX_SPEED_KMH:g} km/h",
         speed_kmh > QUASI_STATIC_MAX_SPEED_KMH),
        (_SAMPLING_REASON,
         output_step_s is not None and not _is_multiple(output_step_s, QUASI_STATIC_STEP_S)),
    )
    present = [name for name, found in reasons if found]
    defaults = SolverSettings()
    period = defaults.output_step_s if output_step_s is None else output_step_s
    if present:
        largest = min([defaults.step_s] + [step for step, found in (
            (PROFILE_STEP_S, profiled), (JOINT_DIP_STEP_S, dips)) if found])
        step = dividing_step(period, largest)  # Exudyn samples evenly only at such a step
        profile_only = profiled and set(present) <= {"profile contact", _SAMPLING_REASON}
        chosen = {"step_s": step,
                  "newton_relative_tolerance": (PROFILE_NEWTON_TOLERANCE if profile_only
                                                else defaults.newton_relative_tolerance),
                  "policy": "dynamic", "reason": present[0]}
        if (profile_only and step == PROFILE_STEP_S
                and _is_multiple(period, PROFILE_COARSE_STEP_S)):
            chosen["coarse_step_s"] = PROFILE_COARSE_STEP_S
        return chosen
    long_step = (speed_kmh <= QUASI_STATIC_LONG_STEP_MAX_KMH
                 and _is_multiple(period, QUASI_STATIC_LONG_STEP_S))
    return {"step_s": QUASI_STATIC_LONG_STEP_S if long_step else QUASI_STATIC_STEP_S,
            "newton_relative_tolerance": QUASI_STATIC_NEWTON_TOLERANCE,
            "policy": "quasi_static", "reason": None}
