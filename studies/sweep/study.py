"""A study of many sweeps (:func:`study_sweep`): one progress bar and one
``sweep_timing.json`` over every :func:`~studies.sweep.run_cases` call inside it."""

from __future__ import annotations

import os
import platform
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

from studies.results import json_text, write_atomic
from studies.sweep.cases import Case
from studies.sweep.progress import _Progress
from studies.sweep.records import _sweep_info

#: The studies in progress (innermost last): :func:`study_sweep`.
_STUDIES: list["StudySweep"] = []


class StudySweep:
    """The sweeps of one study: one progress bar and one ``sweep_timing.json`` over all of them.

    Made by :func:`study_sweep`. Every :func:`run_cases` call inside it is a *sub-sweep*: its
    cases advance the study's bar (cases found finished count at once), and its record (folder,
    counts, wall time, every case with its timing) is added to the study's
    ``<out_dir>/sweep_timing.json``, rewritten after each sub-sweep. ``sweep_info.json`` of a
    folder covers every case the study ran into it. Nested in another study (a study that runs
    studies), it shares that study's bar and its sub-sweeps are recorded in both files.
    """

    def __init__(self, out_dir: str | os.PathLike, *, total: int, progress: bool,
                 parent: "StudySweep | None" = None) -> None:
        self.out = Path(out_dir)
        self.parent = parent
        self.bar = parent.bar if parent is not None else _Progress(0, 0, progress)
        self.start = time.perf_counter()
        self.sweeps: list[dict] = []
        self.folders: dict[Path, dict[str, tuple[Case, dict]]] = {}
        self.expect_cases(total)

    def expect_cases(self, cases: int, *, at_most: bool = False) -> None:
        """Add ``cases`` to the bar's total (``at_most``: an upper bound, e.g. bisections)."""
        self.bar.total += int(cases)
        self.bar.at_most = self.bar.at_most or at_most

    def _record(self, out: Path, cases: Sequence[Case], summaries: Sequence[dict],
                record: dict) -> None:
        try:
            folder = str(out.relative_to(self.out)) or "."
        except ValueError:
            folder = str(out)
        self.sweeps.append({"sweep": len(self.sweeps) + 1, "folder": folder, **record})
        known = self.folders.setdefault(out, {})
        for case, summary in zip(cases, summaries):
            known[case.case_id] = (case, summary)
        ids = sorted(known)
        write_atomic(out / "sweep_info.json", json_text(
            _sweep_info(out, [known[i][0] for i in ids], [known[i][1] for i in ids])))
        if self.sweeps:
            write_atomic(self.out / "sweep_timing.json", json_text(self.timing()))
        if self.parent is not None:
            self.parent._record(out, cases, summaries, record)

    def timing(self) -> dict:
        """The content of the study's ``sweep_timing.json``: totals, then every sub-sweep."""
        sweeps = self.sweeps
        backends = sorted({w["backend"] for w in sweeps})
        return {"backend": backends[0] if len(backends) == 1 else backends,
                "scheduler": next((w["scheduler"] for w in sweeps if w["scheduler"]), None),
                "workers": max((w["workers"] or 0 for w in sweeps), default=0) or None,
                "sub_sweeps": len(sweeps),
                "cases": sum(w["cases_run"] + w["cases_skipped"] for w in sweeps),
                "cases_run": sum(w["cases_run"] for w in sweeps),
                "cases_skipped": sum(w["cases_skipped"] for w in sweeps),
                "wall_time_s": time.perf_counter() - self.start,
                "sweep_wall_time_s": sum(w["wall_time_s"] for w in sweeps),
                "case_wall_time_sum_s": sum(w["case_wall_time_sum_s"] for w in sweeps),
                "host": platform.node(), "sweeps": sweeps}


@contextmanager
def study_sweep(out_dir: str | os.PathLike, *, total: int = 0, progress: bool = True
                ) -> Iterator[StudySweep]:
    """Run the sweeps inside as one study: one progress bar, one ``sweep_timing.json``.

    :func:`studies.registry.run_study` opens one around every study; a study declares the
    cases it plans with :func:`expect_cases` (or ``total``), else the bar grows with each
    sub-sweep.

    Parameters
    ----------
    out_dir : path
        The study's folder (``sweep_timing.json`` goes there).
    total : int
        Cases the study plans (found finished ones included); 0 if not known.
    progress : bool
        Show the bar on stderr (a nested study uses its parent's bar).
    """
    parent = _STUDIES[-1] if _STUDIES else None
    study = StudySweep(out_dir, total=total, progress=progress, parent=parent)
    _STUDIES.append(study)
    try:
        yield study
    finally:
        _STUDIES.remove(study)
        if parent is None:
            study.bar.finish()
            study.bar.close()
        if study.sweeps:
            write_atomic(study.out / "sweep_timing.json", json_text(study.timing()))


def expect_cases(cases: int, *, at_most: bool = False) -> None:
    """Tell the study in progress (:func:`study_sweep`) that it will run ``cases`` more cases
    (``at_most``: an upper bound); nothing outside a study."""
    if _STUDIES:
        _STUDIES[-1].expect_cases(cases, at_most=at_most)
