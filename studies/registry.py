"""Running the named studies of :mod:`studies.catalogue`: ``python -m studies list`` and
``python -m studies run NAME``."""

from __future__ import annotations

import importlib
from pathlib import Path

from studies.catalogue import DESIGN_DIR, STUDIES
from studies.parameters import ParameterError, _suggest

#: Folder of the shipped study designs (``<name>.yaml``, beside their modules).
STUDY_DIR = DESIGN_DIR

#: Study name -> design file given by the user (``python -m studies run FILE.yaml``), read by
#: :func:`load_study_config` instead of the shipped design while that study runs.
_DESIGN_FILES: dict[str, Path] = {}
#: Study name -> that file as given (the label of its error messages).
_DESIGN_LABELS: dict[str, str] = {}

def available_studies() -> dict[str, str]:
    """Study names and their descriptions."""
    return {name: desc for name, (_, desc) in STUDIES.items()}


def load_study_config(name: str) -> dict:
    """The YAML design of a study (``studies/catalogue/<name>.yaml``, or the file given to
    :func:`run_study` for it), validated by :func:`studies.design_schema.validate_design`.

    Raises
    ------
    ParameterError
        One line naming the design file (its name for a shipped design, the path given
        otherwise) and the key: unreadable or not UTF-8 text, YAML syntax, an unknown or
        missing key, a value of the wrong type or outside its range.
    """
    from studies.design_schema import read_design, validate_design

    given = _DESIGN_FILES.get(name)
    path = given if given is not None else STUDY_DIR / f"{name}.yaml"
    label = _DESIGN_LABELS.get(name, str(given)) if given is not None else path.name
    if given is None and not path.is_file():
        raise ParameterError(f"study {name!r} has no design file {path}", file=label)
    data = read_design(path, label)
    if not isinstance(data, dict) or "source" not in data:
        raise ParameterError(f"{label}: expected a mapping with a 'source' key", file=label)
    return validate_design(name, data, file=label)


def study_solver_options(config: dict, name: str) -> dict:
    """The ``solver`` section of a study design: :class:`vehicle_models.SolverSettings` fields
    for every run of the study (numerical settings, not physics), validated.

    Raises
    ------
    ParameterError
        An unknown field (with a suggestion) or a value the settings reject.
    """
    from vehicle_models.settings.solver import SolverSettings

    options = config.get("solver") or {}
    if not isinstance(options, dict):
        raise ParameterError(f"{name}.yaml: solver: expected a mapping of solver settings")
    known = SolverSettings.option_names()
    for key in options:
        if key not in known:
            raise ParameterError(f"{name}.yaml: solver.{key}: unknown solver setting"
                                 f"{_suggest(key, known)}")
    try:
        SolverSettings(**options)
    except ValueError as err:
        raise ParameterError(f"{name}.yaml: {err}") from None
    return dict(options)


def run_module(module, out_dir: Path, *, jobs: int | None, progress: bool, **options) -> dict:
    """Run a study module's ``run`` as one study of sweeps (:func:`studies.sweep.study_sweep`:
    one progress bar and one ``sweep_timing.json`` over all its sweeps); ``options`` go to
    ``run`` (e.g. ``config``)."""
    from studies.sweep import study_sweep

    with study_sweep(out_dir, progress=progress):
        return module.run(out_dir, jobs=jobs, progress=progress, **options)


def run_study(name: str, out_dir: str | Path | None = None, *, jobs: int | None = None,
              progress: bool = True, backend: str | None = None,
              scheduler: str | None = None) -> dict:
    """Run a named study, writing into ``out_dir`` (default ``results/<name>``).

    ``name`` may also be a study design file (``.yaml``): its ``study:`` key (or else its file
    name) says which study it configures, and that study reads it instead of its shipped
    design (default output ``results/<file name>``).

    ``backend`` (``process`` or ``dask``) and ``scheduler`` (a Dask scheduler address) choose
    where the study's sweeps run (:func:`studies.sweep.sweep_backend`); the study code is the
    same either way.

    Returns
    -------
    dict
        The study's summary (also written to ``summary.json``).
    """
    from studies.design_schema import read_design

    design = None
    if str(name).endswith((".yaml", ".yml")):
        design = Path(name)
        data = read_design(design, str(design))
        study = data.get("study", design.stem) if isinstance(data, dict) else design.stem
        if not isinstance(study, str) or study not in STUDIES:
            hint = _suggest(study, sorted(STUDIES)) if isinstance(study, str) else ""
            raise ParameterError(f"{design}: study: expected one of {', '.join(sorted(STUDIES))}"
                                 f" (the file's 'study:' key or its name), got {study!r}{hint}",
                                 file=str(design), key="study")
        name = study
    if name not in STUDIES:
        known = ", ".join(sorted(STUDIES))
        raise ParameterError(f"unknown study {name!r} (known: {known})")
    module = importlib.import_module(STUDIES[name][0])
    out = Path(out_dir) if out_dir is not None else Path("results") / (
        design.stem if design is not None else name)
    if design is not None:
        _DESIGN_FILES[name] = design.resolve()
        _DESIGN_LABELS[name] = str(design)
    try:
        load_study_config(name)  # the whole design is checked before anything runs
        if backend is None and scheduler is None:
            return run_module(module, out, jobs=jobs, progress=progress)
        from studies.sweep import sweep_backend

        with sweep_backend(backend or "dask", scheduler):
            return run_module(module, out, jobs=jobs, progress=progress)
    finally:
        _DESIGN_FILES.pop(name, None)
        _DESIGN_LABELS.pop(name, None)
