"""Configurations of a vehicle run through a curve over a range of speeds, and speed limits.

Shared by the studies ``steering_wear``, ``tilt_comfort`` and ``rail_deflection``. Every run is
a sweep case (``cases/<id>.json``, written as it finishes, skipped when present), so the
bisection of a speed limit reuses the runs of the speed grid and of earlier bisections.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from studies.evaluation.criteria import find_speed_limit
from studies.parameters import load_track
from studies.registry import study_solver_options
from studies.sweep import Case, run_cases
from track import Alignment

KMH = 1.0 / 3.6

#: Criteria of a run's summary: name -> (summary -> value, limit key, True when acceptable).
CRITERIA: dict[str, Callable[[dict, Mapping], bool]] = {
    "safety": lambda s, lim: s.get("status") == "ok" and bool(s.get("safety", {}).get("safe")),
    "wear": lambda s, lim: (s.get("relative_flange_wear") is not None
                            and s["relative_flange_wear"] <= lim["wear_relative"]),
    "comfort": lambda s, lim: (s.get("steady_body_lateral_acceleration_mps2") is not None
                               and s["steady_body_lateral_acceleration_mps2"]
                               <= lim["comfort_mps2"]),
}


def run_duration(track_name: str, speed_kmh: float, *, end_at_curve_share: float) -> float:
    """Time [s] for the car body to reach ``end_at_curve_share`` of the first circular curve."""
    track = load_track(track_name)
    alignment = Alignment(track["alignment"], track["rail_centre_distance"])
    for seg, row in zip(track["alignment"], alignment.segments_table()):
        if seg["type"] == "curve":
            end = row["start"] + end_at_curve_share * (row["end"] - row["start"])
            return end / (speed_kmh * KMH)
    raise ValueError(f"track {track_name!r} has no circular curve")


class ConfigurationRuns:
    """Runs of one configuration (vehicle + overrides) on one track, cached as sweep cases.

    Parameters
    ----------
    out_dir : Path
        Study folder.
    name : str
        Configuration name (part of the case ids).
    vehicle, track : str
        Parameter set names.
    overrides : sequence of str
        ``--set`` items of the configuration.
    end_at_curve_share : float
        Where each run ends (share of the first circular curve).
    jobs : int, optional
        Worker processes for grid runs.
    progress : bool
        Print per-case progress.
    options : mapping, optional
        Solver settings of every run (a study's ``solver`` section).
    """

    def __init__(self, out_dir: Path, name: str, *, vehicle: str, track: str,
                 overrides: Sequence[str], end_at_curve_share: float,
                 jobs: int | None = None, progress: bool = True,
                 options: Mapping[str, Any] | None = None) -> None:
        self.options = dict(options or {})
        self.out_dir, self.name = out_dir, name
        self.vehicle, self.track, self.overrides = vehicle, track, tuple(overrides)
        self.end_at_curve_share = end_at_curve_share
        self.jobs, self.progress = jobs, progress
        self.summaries: dict[float, dict] = {}

    def case(self, speed_kmh: float) -> Case:
        """The sweep case of this configuration at a speed."""
        return Case(case_id=f"{self.track}_{self.name}_v{speed_kmh:07.2f}",
                    vehicle=self.vehicle, track=self.track, speed_kmh=float(speed_kmh),
                    duration_s=run_duration(self.track, speed_kmh,
                                            end_at_curve_share=self.end_at_curve_share),
                    overrides=self.overrides, options=dict(self.options),
                    labels={"configuration": self.name, "track": self.track,
                            "speed_kmh": float(speed_kmh)})

    def run(self, speeds: Sequence[float]) -> list[dict]:
        """Summaries at ``speeds`` (running the missing ones in parallel)."""
        run_together([(self, speeds)])
        return [self.summaries[float(v)] for v in speeds]

    def speed_limit(self, criterion: str, limits: Mapping, *, low_kmh: float, high_kmh: float,
                    tolerance_kmh: float) -> float:
        """Highest speed [km/h] meeting a criterion of :data:`CRITERIA`, by bisection."""
        test = CRITERIA[criterion]
        return find_speed_limit(lambda v: test(self.run([v])[0], limits), low_kmh=low_kmh,
                                high_kmh=high_kmh, tolerance_kmh=tolerance_kmh)


def planned_cases(configurations: int, speeds: Sequence[float], *, limits: int = 0,
                  tolerance_kmh: float | None = None) -> int:
    """Most cases ``configurations`` need on the speed grid and for ``limits`` speed-limit
    bisections each (:func:`grid_speed_limits`): a bracket of the widest grid step ``w`` takes
    ``ceil(log2(w / tolerance))`` midpoints; brackets that end on the grid, coinciding
    midpoints and finished cases need fewer. For a study's progress bar
    (:func:`studies.sweep.expect_cases`)."""
    grid = sorted(float(v) for v in speeds)
    widest = max((b - a for a, b in zip(grid, grid[1:])), default=0.0)
    steps = (math.ceil(math.log2(widest / tolerance_kmh))
             if limits and tolerance_kmh and widest > tolerance_kmh else 0)
    return configurations * (len(grid) + limits * steps)


def run_together(requests: Sequence[tuple[ConfigurationRuns, Sequence[float]]]) -> None:
    """Run the missing cases of several configurations at their speeds as one sweep (all
    workers busy), storing the summaries in each :class:`ConfigurationRuns`.

    The configurations must share their study folder; jobs and progress are the first one's.
    """
    todo: dict[str, tuple[ConfigurationRuns, float]] = {}
    for runs, speeds in requests:
        for v in speeds:
            if float(v) not in runs.summaries:
                case = runs.case(float(v))
                todo[case.case_id] = (runs, float(v))
    if not todo:
        return
    first = next(iter(todo.values()))[0]
    cases = [runs.case(v) for runs, v in todo.values()]
    for s in run_cases(cases, first.out_dir, jobs=first.jobs, progress=first.progress):
        runs, v = todo[s["case_id"]]
        runs.summaries[v] = s


def grid_speed_limits(tasks: Sequence[tuple[ConfigurationRuns, str, Mapping]],
                      speeds: Sequence[float], *, tolerance_kmh: float) -> list[dict]:
    """Speed limits of several (configuration, criterion, limits), bracketed on the speed grid
    and bisected together: each bisection round runs the midpoints of every open bracket as one
    sweep. The result of each task is that of :func:`grid_speed_limit`.

    Returns
    -------
    list of dict
        Per task, ``speed_kmh`` and ``bound`` as :func:`grid_speed_limit`.
    """
    grid = sorted(float(v) for v in speeds)
    run_together([(runs, grid) for runs, _, _ in tasks])
    results: list[dict | None] = [None] * len(tasks)
    brackets: dict[int, list[float]] = {}
    for k, (runs, criterion, limits) in enumerate(tasks):
        test = CRITERIA[criterion]
        passes = [test(s, limits) for s in runs.run(grid)]
        if all(passes):
            results[k] = {"speed_kmh": grid[-1], "bound": "above grid"}
        elif not passes[0]:
            results[k] = {"speed_kmh": None, "bound": "below grid"}
        else:
            first_fail = passes.index(False)
            brackets[k] = [grid[first_fail - 1], grid[first_fail]]
    while True:
        open_ = {k: 0.5 * (lo + hi) for k, (lo, hi) in brackets.items() if hi - lo > tolerance_kmh}
        if not open_:
            break
        run_together([(tasks[k][0], [mid]) for k, mid in open_.items()])
        for k, mid in open_.items():
            runs, criterion, limits = tasks[k]
            holds = CRITERIA[criterion](runs.run([mid])[0], limits)
            brackets[k][0 if holds else 1] = mid
    for k, (lo, _) in brackets.items():
        results[k] = {"speed_kmh": lo, "bound": "found"}
    return results


def grid_speed_limit(runs: ConfigurationRuns, criterion: str, limits: Mapping,
                     speeds: Sequence[float], *, tolerance_kmh: float) -> dict:
    """Speed limit of a criterion: bracketed on the speed grid, then bisected.

    Returns
    -------
    dict
        ``speed_kmh`` (highest speed meeting the criterion, within ``tolerance_kmh``; None if
        the lowest grid speed fails already) and ``bound`` (``"found"``, ``"above grid"`` when
        every grid speed passes - the limit is then at least the highest - or ``"below grid"``).
    """
    return grid_speed_limits([(runs, criterion, limits)], speeds, tolerance_kmh=tolerance_kmh)[0]


def summary_rows(runs: Sequence[ConfigurationRuns], speeds: Sequence[float]) -> list[dict]:
    """One row per configuration and grid speed with the indicators the studies plot."""
    rows = []
    for cfg in runs:
        for v, s in zip(speeds, cfg.run(speeds)):
            ws1 = ((s.get("steady_curving") or {}).get("wheelsets") or {}).get("ws1", {})
            rows.append({
                "configuration": cfg.name, "track": cfg.track, "speed_kmh": float(v),
                "status": s.get("status"),
                "relative_flange_wear": s.get("relative_flange_wear"),
                "flange_wear_depth_per_10000km_m": s.get("flange_wear_depth_per_10000km_m"),
                "tread_wear_depth_per_10000km_m": s.get("tread_wear_depth_per_10000km_m"),
                "ws1_lateral_displacement_m": ws1.get("lateral_displacement_m"),
                "max_Y_over_Q": s.get("max_Y_over_Q"),
                "safe": (s.get("safety") or {}).get("safe"),
                "max_sum_Y_N": (s.get("safety") or {}).get("max_sum_Y_N"),
                "ws1_outer_flange_force_N": ws1.get("outer_flange_force_N"),
                "ws1_angle_of_attack_rad": ws1.get("angle_of_attack_rad"),
                "ws1_outer_rail_deflection_m": ws1.get("outer_rail_deflection_m"),
                "max_rail_lateral_deflection_m": s.get("max_rail_lateral_deflection_m"),
                "body_lateral_acceleration_mps2": s.get("steady_body_lateral_acceleration_mps2"),
                "max_body_tilt_rad": s.get("max_body_tilt_rad"),
            })
    return rows


def series(rows: Sequence[dict], key: str, *, by: str = "configuration") -> dict:
    """``{label: (speeds, values)}`` of the rows whose value is present, for plotting."""
    out: dict = {}
    for row in rows:
        if row[key] is not None and row["status"] == "ok":
            v, y = out.setdefault(str(row[by]), ([], []))
            v.append(row["speed_kmh"])
            y.append(row[key])
    return out


def configuration_runs(out_dir: Path, config: Mapping, *, jobs: int | None,
                       progress: bool) -> tuple[list[ConfigurationRuns], list[float]]:
    """The configurations of a study design on its track, all run over the speed grid as one
    sweep (with the design's ``solver`` settings)."""
    options = study_solver_options(config, config.get("name", "study"))
    runs = [ConfigurationRuns(out_dir, name, vehicle=config["vehicle"], track=config["track"],
                              overrides=ov, end_at_curve_share=config["end_at_curve_share"],
                              jobs=jobs, progress=progress, options=options)
            for name, ov in config["configurations"].items()]
    speeds = [float(v) for v in config["speeds_kmh"]]
    run_together([(r, speeds) for r in runs])
    return runs, speeds
