"""Fixtures of the sweep tests: the repository root on ``sys.path`` (spawned workers import
``tests.studies.sweep.runners`` by name) and the tiny real sweep run once."""

from __future__ import annotations

import pytest

from studies.sweep import run_cases
from tests.studies.sweep.runners import ROOT, tiny_cases


@pytest.fixture(autouse=True)
def _root_on_path(monkeypatch):
    """Spawned workers import ``tests.studies.sweep.runners`` by name; they inherit the
    parent's sys.path."""
    monkeypatch.syspath_prepend(str(ROOT))


@pytest.fixture(scope="session")
def serial_tiny(tmp_path_factory):
    """The tiny real sweep with jobs=1 (in this process): folder and summaries; once per
    test process, shared by the modules that compare with it."""
    out = tmp_path_factory.mktemp("serial") / "study"
    return out, run_cases(tiny_cases(), out, jobs=1, progress=False)
