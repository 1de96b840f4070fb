"""The step policy: time step and Newton tolerance chosen from a case for a run given
neither (:func:`case_step_policy`), with the constants it chooses from."""

from __future__ import annotations

from vehicle_models.settings.solver import SolverSettings
from vehicle_models.settings.step_schedule import _is_multiple, dividing_step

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
#: Step of a profile-contact run away from the alignment's kinks [s]
#: (:func:`~vehicle_models.settings.step_schedule.step_schedule`; :func:`case_step_policy` takes it
#: when the profile contact is the case's only dynamic property and the sampling period is a
#: multiple of it).
PROFILE_COARSE_STEP_S = 2.5e-3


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
    a multiple of it (``coarse_step_s``,
    :func:`~vehicle_models.settings.step_schedule.step_schedule`), a track with rail-joint dips
    likewise with :data:`JOINT_DIP_STEP_S` (the smaller of the two when both apply); any other with
    the :class:`SolverSettings` defaults (2 ms, or the largest step below it that divides the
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
        (:func:`vehicle_models.run.initial_state.starts_off_straight`).

    Returns
    -------
    dict
        ``step_s`` [s], ``newton_relative_tolerance`` [-], ``policy`` (``quasi_static`` or
        ``dynamic``) and ``reason`` (the first property that asks for the dynamic settings,
        or None); for a case whose only dynamic property is the profile contact, sampled at a
        multiple of :data:`PROFILE_COARSE_STEP_S`, also ``coarse_step_s``
        (:data:`PROFILE_COARSE_STEP_S`: :func:`~vehicle_models.settings.step_schedule.step_schedule`
        away from the alignment's kinks).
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
