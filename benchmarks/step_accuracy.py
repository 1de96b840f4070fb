"""Benchmark: the default step policy against a 1 ms / Newton 1e-6 reference on the dynamic
cases of issue 15 (not a test).

Each check runs its case twice, one run at a time in this process: with the default settings
(no step or Newton option: :func:`studies.simulate` picks them from the case,
``vehicle_models.settings.step_policy.case_step_policy``; the policy each run took is printed)
and with the reference settings (``step_s=1e-3, newton_relative_tolerance=1e-6``); both
are given the sampling period named below (the policy takes it into account). Before
the timed runs a 0.02 s run of each case loads or compiles its machine code
(``SolverSettings.machine_code``), so that the CPU times printed are the runs' own.

- ``hunting``: the nonlinear critical speed of the ``critical_speed`` study
  (``uz_highspeed_2axle`` on ``straight``, 6 mm lateral disturbance, hunting when the last
  quarter's peak exceeds 1 mm and is at least 90 % of the quarter before), found by the
  study's own bisection (``studies.catalogue.critical_speed._nonlinear_search``) between its
  design's shares of the linear critical speed, with a bisection tolerance of
  :data:`HUNTING_TOLERANCE_KMH` instead of the design's 5 km/h and the design's 8 s per
  probe (``--quick``: 4 s, the onset then depends on that shorter duration for both runs
  alike). Criterion: both critical speeds within 1 km/h.
- ``imbalance``: the seed 001 imbalance line on rigid straight track: ``uz_highspeed_2axle``
  on ``straight`` at 200 km/h with the ``wheelset_dynamics`` study's imbalance on every
  wheelset (its design, 0.25 kg m on the left wheel), 10 s sampled at 2 ms (``--quick``:
  4 s); the line in the leading wheelset's left wheel load and its vertical acceleration
  after 0.5 s: frequency (the peak of the Hann-windowed spectrum, refined to the maximum of
  its continuous Fourier transform; expected the wheel rotation frequency V / (2 pi r0))
  and amplitude (least-squares sinusoid at that frequency). Criteria (this benchmark's, the
  issue names none): frequency within :data:`LINE_FREQUENCY_TOLERANCE_HZ`, amplitude within
  :data:`LINE_AMPLITUDE_TOLERANCE`.
- ``imbalance_supports``: the same line on the seed 001 inertial elastic track (the
  supports of ``straight_erri_low_elastic`` without their stiffness variation, no
  irregularities, as in ``tests/vehicle_models/test_track_windows.py``), 3 s (``--quick``:
  1.2 s), after 0.4 s.
- ``joints``: rail-joint impacts, ``uz_highspeed_2axle`` on ``straight`` with the dipped
  joints of :data:`JOINT_DIPS` (1 m and 0.5 m long) at :data:`JOINT_SPEEDS_KMH`, 2 s sampled
  at 2 ms (the reference at 1 ms, compared at its 2 ms samples; its 1 ms peak is printed
  too): the largest wheel load Q of all wheels. Criterion: within 2 %.
- ``profile``: the profile-contact case of ``benchmarks/reference_case.py``
  (``manchester_vehicle1``, S1002 / UIC60, ``curve_R600_h150_1435``, 120 km/h, 20 s) with
  the default settings, 2.5, 3 and 4 ms steps at Newton 1e-4 and 1e-3 and a finer 0.5 ms /
  1e-6 run (the reference's own convergence), each sampled at the smallest multiple of its
  step (the default run's: the step its policy takes) not below 2 ms
  (``--profile-options``, ``--profile-speed``: other settings, speed),
  against the reference: the steady curving means of ``reference_case.py`` within 0.1 %,
  the sampled peaks of the flange force and Y/Q within 1 %, and their largest 2 m sliding
  means (EN 14363's Y/Q, ``summary["evaluation"]``; the same window on the flange force)
  within 1 %.

Prints per check a table: quantity, default value, reference value, difference, tolerance,
ok / EXCEEDED, and each run's CPU seconds (process time of the whole run, model build and
post-processing included) per simulated second. Usage::

    python benchmarks/step_accuracy.py [--only hunting|imbalance|imbalance_supports|joints|
                                        profile] [--quick] [--json PATH]
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

# the project's packages from this checkout when it is not installed, and reference_case
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

VEHICLE = "uz_highspeed_2axle"
#: The reference settings of issue 15.
REFERENCE = {"step_s": 1.0e-3, "newton_relative_tolerance": 1.0e-6}
#: Bisection tolerance of the critical speed search [km/h], well below the 1 km/h criterion.
HUNTING_TOLERANCE_KMH = 0.25
HUNTING_CRITERION_KMH = 1.0
#: Speed of the imbalance line [km/h] (seed 001: 18.6 Hz wheel rotation at 200 km/h).
IMBALANCE_SPEED_KMH = 200.0
LINE_FREQUENCY_TOLERANCE_HZ = 0.1
LINE_AMPLITUDE_TOLERANCE = 0.02
#: Dipped rail joints (assumption of this benchmark, not measured values): a one-cosine dip
#: 1 mm deep on both rails at every rail joint, 25 m apart (the rail length of 1520 mm
#: jointed track, the ``rail_length`` of the seed 001 stiffness variation in
#: ``straight_erri_low_elastic``), the first joint 20 m ahead of the car-body centre so that
#: every wheelset crosses at least two in 2 s at 100 km/h; 1 m long, and 0.5 m long for a
#: sharper joint (:data:`JOINT_DIP_LENGTHS_M`). Both unload the wheels at 160 km/h (an
#: impact on landing).
JOINT_DIPS = [{"type": "periodic_dip", "rail": "both", "period": 25.0, "start": 20.0,
               "length": 1.0, "depth": 1.0e-3}]
JOINT_DIP_LENGTHS_M = (1.0, 0.5)
JOINT_SPEEDS_KMH = (100.0, 130.0, 160.0)
JOINT_TOLERANCE = 0.02
#: Sampling of the dynamic checks [s]: the dynamic cases' step (the peaks need it; the
#: default 10 ms would miss a 20 ms impact; over rail-joint dips the policy then takes 1 ms).
SAMPLING_S = 2.0e-3
#: Settings of the ``profile`` check compared with the reference (``--quick``: the first two).
PROFILE_SETTINGS = {
    "default": {},
    "finer 0.5 ms / 1e-6": {"step_s": 5.0e-4, "newton_relative_tolerance": 1.0e-6},
    **{f"{step * 1e3:g} ms / {tol:g}": {"step_s": step, "newton_relative_tolerance": tol}
       for step in (2.5e-3, 3.0e-3, 4.0e-3) for tol in (1.0e-4, 1.0e-3)},
}
STEADY_TOLERANCE, PEAK_TOLERANCE = 1.0e-3, 1.0e-2
#: Window of the sliding means of the ``profile`` check's peaks [m] (EN 14363's 2 m).
SLIDING_WINDOW_M = 2.0
CHECKS = ("hunting", "imbalance", "imbalance_supports", "joints", "profile")


def _timed(label: str, runs: list, **kwargs):
    """``studies.simulate(**kwargs)`` with its process CPU time recorded in ``runs``."""
    import studies

    cpu = time.process_time()
    result = studies.simulate(**kwargs)
    cpu = time.process_time() - cpu
    runs.append({"run": label, "cpu_s": cpu, "simulated_s": result.summary["simulated_time_s"],
                 "status": result.status, "step_policy": result.summary["step_policy"]})
    return result


def _warm_up(**kwargs) -> None:
    """A 0.02 s run of the case: loads or compiles its machine code before the timed runs."""
    import studies

    studies.simulate(**{**kwargs, "duration_s": 0.02})


def _row(quantity: str, default: float, reference: float, tolerance: float, *,
         relative: bool, unit: str = "") -> dict:
    difference = default - reference
    error = abs(difference) / max(abs(reference), 1e-300) if relative else abs(difference)
    return {"quantity": quantity, "default": default, "reference": reference,
            "difference": difference, "error": error, "tolerance": tolerance,
            "relative": relative, "unit": unit, "ok": bool(error <= tolerance)}


# ------------------------------------------------------------------------------- hunting
def check_hunting(quick: bool) -> dict:
    """Nonlinear critical speed, default vs reference (the study's bisection)."""
    from studies.catalogue.critical_speed import _nonlinear_search, exudyn_min_damping
    from studies.parameters import load_track, load_vehicle
    from studies.registry import load_study_config
    from vehicle_models.linear.stability import first_instability

    cfg = copy.deepcopy(load_study_config("critical_speed"))
    cfg["speed_tolerance_kmh"] = HUNTING_TOLERANCE_KMH
    if quick:
        cfg["run_duration_s"] = 4.0
    cpu = time.process_time()
    linear = first_instability(
        exudyn_min_damping(load_vehicle(cfg["vehicle"]), load_track(cfg["track"])),
        [float(v) for v in cfg["linear_speeds_kmh"]], tolerance=0.5)
    linear_cpu = time.process_time() - cpu
    reference = linear or float(cfg["linear_speeds_kmh"][-1])
    _warm_up(vehicle=cfg["vehicle"], track=cfg["track"], speed_kmh=reference,
             duration_s=0.02, initial_lateral_m=cfg["disturbance_m"])
    found, runs = {}, []
    for label, options in (("default", None), ("reference", REFERENCE)):
        probes: list[dict] = []
        cpu = time.process_time()
        with tempfile.TemporaryDirectory(prefix=f"step_accuracy_{label}_") as tmp:
            found[label] = _nonlinear_search(cfg, cfg["vehicle"], cfg["track"], reference,
                                             Path(tmp), probes, progress=False,
                                             solver_options=options)
        policies = sorted({json.dumps(p.get("step_policy"), sort_keys=True) for p in probes})
        runs.append({"run": label, "cpu_s": time.process_time() - cpu,
                     "simulated_s": len(probes) * cfg["run_duration_s"],
                     "status": ",".join(sorted({p["status"] for p in probes})),
                     "probes": len(probes),
                     "step_policy": [json.loads(p) for p in policies],
                     "speeds_kmh": sorted(
                         (round(p["speed_kmh"], 3), bool(p["hunting"])) for p in probes)})
    rows = []
    if found["default"] is not None and found["reference"] is not None:
        rows.append(_row("default: nonlinear critical speed [km/h]", found["default"],
                         found["reference"], HUNTING_CRITERION_KMH, relative=False))
    return {"check": "hunting", "rows": rows, "runs": runs, "found_kmh": found,
            "notes": [f"linear critical speed (Exudyn) {linear} km/h ({linear_cpu:.1f} s CPU),"
                      f" bracket {cfg['nonlinear_low_share'] * reference:.2f}-"
                      f"{cfg['nonlinear_high_share'] * reference:.2f} km/h, bisection to "
                      f"{HUNTING_TOLERANCE_KMH} km/h, {cfg['run_duration_s']:g} s per probe"]}


# ----------------------------------------------------------------------------- imbalance
def spectral_line(t: np.ndarray, x: np.ndarray, *, near_hz: float,
                  band_hz: float = 3.0) -> tuple[float, float]:
    """Frequency [Hz] and amplitude [unit of ``x``] of the strongest line of ``x(t)``
    within ``band_hz`` of ``near_hz``.

    The peak of the Hann-windowed, 16 times zero-padded spectrum, refined to the maximum of
    the windowed signal's continuous Fourier transform (bounded scalar search within one
    padded bin); the amplitude is that of the least-squares sinusoid (with a constant) at the
    refined frequency."""
    from scipy.optimize import minimize_scalar

    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float) - np.mean(x)
    dt = float(t[1] - t[0])
    window = np.hanning(len(x))
    n = 16 * len(x)
    freq = np.fft.rfftfreq(n, dt)
    spectrum = np.abs(np.fft.rfft(x * window, n=n))
    band = np.abs(freq - near_hz) <= band_hz
    peak = freq[band][np.argmax(spectrum[band])]
    tau = t - t[0]

    def negative_magnitude(f: float) -> float:
        return -abs(np.sum(x * window * np.exp(-2j * np.pi * f * tau)))

    bin_hz = freq[1] - freq[0]
    f = minimize_scalar(negative_magnitude, bounds=(peak - bin_hz, peak + bin_hz),
                        method="bounded", options={"xatol": 1e-6}).x
    basis = np.column_stack([np.cos(2 * np.pi * f * tau), np.sin(2 * np.pi * f * tau),
                             np.ones_like(tau)])
    a, b, _ = np.linalg.lstsq(basis, x, rcond=None)[0]
    return float(f), float(np.hypot(a, b))


def _supports_overrides() -> dict:
    """The seed 001 supports of ``straight_erri_low_elastic`` without their stiffness
    variation, as a track override of ``straight`` (``test_track_windows``' elastic track)."""
    from studies.parameters import load_track

    supports = copy.deepcopy(load_track("straight_erri_low_elastic")["supports"])
    supports.pop("stiffness_variation")
    return {"supports": supports}


def check_imbalance(quick: bool, *, supports: bool = False) -> dict:
    """The imbalance line, default vs reference."""
    from studies.registry import load_study_config

    imbalance = load_study_config("wheelset_dynamics")["imbalance"]
    track_overrides = _supports_overrides() if supports else {}
    if supports:  # the Python connectors of the supports cost more per step
        duration, settle = (1.2 if quick else 3.0), 0.4
    else:
        duration, settle = (4.0 if quick else 10.0), 0.5
    case = {"vehicle": VEHICLE, "track": "straight", "speed_kmh": IMBALANCE_SPEED_KMH,
            "duration_s": duration, "output_step_s": SAMPLING_S,
            "overrides": {"vehicle": {"wheelset.imbalance": dict(imbalance)},
                          "track": track_overrides}}
    _warm_up(**case)
    runs, lines = [], {}
    r0 = None
    for label, options in (("default", {}), ("reference", REFERENCE)):
        result = _timed(label, runs, **case, **options)
        r0 = result.summary["parameters"]["vehicle"]["wheelset"]["rolling_radius"]
        expected = result.summary["mean_speed_mps"] / (2 * np.pi * r0)
        mask = result["t"] > settle
        lines[label] = {k: spectral_line(result["t"][mask], result[k][mask], near_hz=expected)
                        for k in ("ws1.left.Q", "ws1.a_vert")}
        lines[label]["expected_hz"] = expected
    rows = []
    for key, unit in (("ws1.left.Q", "N"), ("ws1.a_vert", "m/s2")):
        (f_d, a_d), (f_r, a_r) = lines["default"][key], lines["reference"][key]
        rows.append(_row(f"default: line frequency {key} [Hz]", f_d, f_r,
                         LINE_FREQUENCY_TOLERANCE_HZ, relative=False))
        rows.append(_row(f"default: line amplitude {key} [{unit}]", a_d, a_r,
                         LINE_AMPLITUDE_TOLERANCE, relative=True))
    name = "imbalance_supports" if supports else "imbalance"
    return {"check": name, "rows": rows, "runs": runs,
            "notes": [f"V / (2 pi r0) = {lines['default']['expected_hz']:.4f} Hz (default run's "
                      f"mean speed), {lines['reference']['expected_hz']:.4f} Hz (reference); "
                      f"r0 {r0} m; imbalance {imbalance}; {duration:g} s, window after "
                      f"{settle:g} s"]}


# -------------------------------------------------------------------------------- joints
def _peak_q(result, *, every_s: float | None = None) -> float:
    """Largest wheel load Q of all wheels [N], at the samples on multiples of ``every_s``."""
    t = result["t"]
    keep = np.ones(len(t), bool)
    if every_s is not None:
        keep = np.abs(t / every_s - np.round(t / every_s)) < 1e-6
    return float(max(result[k][keep].max() for k in result.timeseries if k.endswith(".Q")))


def check_joints(quick: bool) -> dict:
    """Peak wheel load over dipped rail joints, default vs reference."""
    speeds = JOINT_SPEEDS_KMH[-1:] if quick else JOINT_SPEEDS_KMH
    rows, runs, notes = [], [], []
    for length, speed in ((length, speed) for length in JOINT_DIP_LENGTHS_M
                          for speed in speeds):
        dips = [dict(dip, length=length) for dip in JOINT_DIPS]
        case = {"vehicle": VEHICLE, "track": "straight", "speed_kmh": speed, "duration_s": 2.0,
                "overrides": {"track": {"irregularities": dips}}}
        _warm_up(**case, output_step_s=SAMPLING_S)
        name = f"{length:g} m dips, {speed:g} km/h"
        default = _timed(f"default {name}", runs, **case, output_step_s=SAMPLING_S)
        reference = _timed(f"reference {name}", runs, **case, output_step_s=1.0e-3,
                           **REFERENCE)
        peak_ref = _peak_q(reference, every_s=SAMPLING_S)
        rows.append(_row(f"default: peak wheel load Q, {name} [N]",
                         _peak_q(default), peak_ref, JOINT_TOLERANCE, relative=True))
        notes.append(f"{name}: reference peak Q at its 1 ms samples "
                     f"{_peak_q(reference):.0f} N; static wheel load "
                     f"{default.summary['static_wheel_load_N']:.0f} N; smallest Q default "
                     f"{min(default[k].min() for k in default.timeseries if k.endswith('.Q')):.0f}"
                     f" N")
    return {"check": "joints", "rows": rows, "runs": runs, "notes": notes}


# ------------------------------------------------------------------------------- profile
def _profile_values(result) -> dict:
    """Steady curving means (``reference_case.STEADY``), sampled peaks and largest 2 m
    sliding means of the flange force and Y/Q of a profile run."""
    from reference_case import STEADY

    from studies.evaluation.criteria import sliding_mean
    from studies.evaluation import resample_over_distance
    from studies.evaluation.metrics import steady_curve_mask

    mask = steady_curve_mask(result.timeseries)
    flange = {k: result[k] for k in result.timeseries if k.endswith(".flange")}
    grid, res = resample_over_distance(result["s"], flange)
    summary = result.summary
    return {
        **{f"steady mean {k}": float(np.mean(result[k][mask])) for k in STEADY},
        "sampled peak flange force [N]": summary["max_flange_force_N"],
        "sampled peak Y/Q": summary["max_Y_over_Q"],
        f"{SLIDING_WINDOW_M:g} m mean peak flange force [N]": float(max(
            sliding_mean(grid, v, SLIDING_WINDOW_M).max() for v in res.values())),
        f"{SLIDING_WINDOW_M:g} m mean peak Y/Q (EN 14363)":
            summary["evaluation"]["Y_over_Q_2m_max"],
    }


def _sampling(step_s: float) -> float:
    """Output step of a run with step ``step_s`` [s]: the smallest multiple of it not below
    :data:`SAMPLING_S` (an output period that is no multiple of the step samples at uneven
    times)."""
    return step_s * max(1, int(np.ceil(SAMPLING_S / step_s - 1e-9)))


def check_profile(quick: bool, *, options: list[dict] | None = None,
                  speed_kmh: float | None = None) -> dict:
    """The profile-contact case at larger steps (or with ``options``, a list of solver
    option sets), against the reference."""
    from reference_case import PROFILE_CASE

    vehicle, track, speed = PROFILE_CASE
    speed = speed if speed_kmh is None else speed_kmh
    case = {"vehicle": vehicle, "track": track, "speed_kmh": speed, "duration_s": 20.0}
    _warm_up(**case)
    chosen = (PROFILE_SETTINGS if options is None
              else {(json.dumps(o, sort_keys=True) if o else "default"): o for o in options})
    settings = {"reference": REFERENCE, **chosen}
    if quick:
        settings = dict(list(settings.items())[:3])
    from studies.simulation import resolve_case
    from vehicle_models.settings.step_policy import case_step_policy

    # the default run sampled at a multiple of the step its policy takes at the default
    # sampling period (which the sampling chosen here then keeps)
    policy_step = case_step_policy(*resolve_case(vehicle, track), speed_kmh=speed,
                                   initial_lateral_m=0.0)["step_s"]
    runs, values = [], {}
    for label, options in settings.items():
        sampling = _sampling(options.get("step_s", policy_step))
        values[label] = _profile_values(_timed(label, runs, **case, output_step_s=sampling,
                                               **options))
    rows = []
    for label in settings:
        if label == "reference":
            continue
        for key, ref in values["reference"].items():
            tolerance = STEADY_TOLERANCE if key.startswith("steady") else PEAK_TOLERANCE
            rows.append(_row(f"{label}: {key}", values[label][key], ref, tolerance,
                             relative=True))
    return {"check": "profile", "rows": rows, "runs": runs,
            "notes": [f"{vehicle} on {track}, {speed:g} km/h, 20 s; each run sampled at the "
                      f"smallest multiple of its step not below {SAMPLING_S * 1e3:g} ms"]}


def _print(report: dict) -> None:
    print(f"\n== {report['check']}")
    for note in report["notes"]:
        print(f"   {note}")
    for run in report["runs"]:
        policy = run["step_policy"]
        policy = policy if isinstance(policy, list) else [policy]
        shown = "; ".join(
            f"{p['policy']} {p['step_s'] * 1e3:g} ms / {p['newton_relative_tolerance']:g}"
            + (f" ({p['reason']})" if p.get("reason") else "") for p in policy)
        extra = f", {run['probes']} probes" if "probes" in run else ""
        print(f"   run {run['run']:32s} {run['status']}, {run['cpu_s']:7.1f} s CPU for "
              f"{run['simulated_s']:g} s simulated ({run['cpu_s'] / run['simulated_s']:.3f} "
              f"CPU/simulated){extra}; step: {shown}")
        if "speeds_kmh" in run:
            print("     probes (km/h, hunting): " + ", ".join(
                f"{v:g} {'H' if h else '-'}" for v, h in run["speeds_kmh"]))
    width = max([40] + [len(row["quantity"]) for row in report["rows"]])
    print(f"   {'quantity':{width}s} {'value':>14s} {'reference':>14s} {'difference':>12s} "
          f"{'tolerance':>10s}  result")
    for row in report["rows"]:
        tolerance = (f"{row['tolerance']:.1%}" if row["relative"]
                     else f"{row['tolerance']:g}")
        difference = (f"{row['difference']:+.4g} ({row['error']:.2%})" if row["relative"]
                      else f"{row['difference']:+.4g}")
        print(f"   {row['quantity']:{width}s} {row['default']:14.6g} {row['reference']:14.6g} "
              f"{difference:>12s} {tolerance:>10s}  {'ok' if row['ok'] else 'EXCEEDED'}")
    if not report["rows"]:
        print("   no comparison (a search found no critical speed)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", choices=CHECKS, default=None, help="run one check")
    parser.add_argument("--quick", action="store_true",
                        help="shorter runs (hunting 4 s probes, imbalance 4 s, joints at the "
                             "highest speed only, profile: default and finer only)")
    parser.add_argument("--profile-options", default=None,
                        help="JSON list of solver option sets replacing the profile check's "
                             "settings, e.g. '[{\"step_s\": 0.0015}]'")
    parser.add_argument("--profile-speed", type=float, default=None,
                        help="speed of the profile check [km/h] (default: reference_case's)")
    parser.add_argument("--json", default=None, help="also write the results to this file")
    args = parser.parse_args()
    chosen = [args.only] if args.only else list(CHECKS)
    print(f"platform: {platform.platform()}, Python {platform.python_version()}, "
          f"os.getloadavg() at start {os.getloadavg()[0]:.2f}; reference settings {REFERENCE}")
    reports = []
    for name in chosen:
        if name == "hunting":
            report = check_hunting(args.quick)
        elif name == "joints":
            report = check_joints(args.quick)
        elif name == "profile":
            report = check_profile(args.quick, options=(
                json.loads(args.profile_options) if args.profile_options else None),
                speed_kmh=args.profile_speed)
        else:
            report = check_imbalance(args.quick, supports=name == "imbalance_supports")
        _print(report)
        reports.append(report)
        sys.stdout.flush()
    if args.json:
        Path(args.json).write_text(json.dumps(reports, indent=1), encoding="utf-8")


if __name__ == "__main__":
    main()
