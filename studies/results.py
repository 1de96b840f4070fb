"""Result objects: a time-series table, a summary, atomic writing and ``plot()``."""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


class OutputError(OSError):
    """An output folder cannot take a result: it is a file, cannot be created, is read-only
    or its disk is full. The message names the folder (never a temporary file); ``errno``
    is the system's error number when there is one.
    """

    @classmethod
    def of(cls, exc: OSError, message: str) -> "OutputError":
        """The error ``message`` for the system error ``exc`` (its errno kept, its file name,
        perhaps a temporary one, left out)."""
        err = cls(message)
        err.errno = exc.errno
        return err


#: Bytes a result needs on disk per recorded sample: a row of timeseries.csv (about 200
#: columns of up to 24 characters) [bytes].
CSV_ROW_BYTES = 5_000
#: Bytes every result needs besides its rows (summary.json, headers) [bytes].
RESULT_BASE_BYTES = 1_000_000


def prepare_output(out_dir: str | os.PathLike, *, expected_bytes: int = RESULT_BASE_BYTES) -> Path:
    """Make sure a result can be written to ``out_dir`` before any work is done.

    The folder is created (with its parents) if needed, a probe file is written into it and
    removed, and the free space is compared with ``expected_bytes``.

    Parameters
    ----------
    out_dir : str or os.PathLike
        Output folder.
    expected_bytes : int
        Size of the files to be written [bytes] (see :data:`CSV_ROW_BYTES`).

    Returns
    -------
    Path
        The folder.

    Raises
    ------
    OutputError
        ``out_dir`` is an existing file, cannot be created, cannot be written to, or has less
        than ``expected_bytes`` free.
    """
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise OutputError(f"output folder {str(out)!r}: exists and is not a folder (expected "
                          "a folder for summary.json and timeseries.csv)")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError.of(exc, f"output folder {str(out)!r}: cannot create it "
                          f"({exc.strerror or type(exc).__name__})") from None
    try:
        fd, probe = tempfile.mkstemp(prefix=".write-probe.", dir=out)
    except OSError as exc:
        raise OutputError.of(exc, f"output folder {str(out)!r}: cannot write into it "
                          f"({exc.strerror or type(exc).__name__})") from None
    try:
        os.write(fd, b"\0" * 4096)
        os.fsync(fd)
    except OSError as exc:
        raise OutputError.of(exc, f"output folder {str(out)!r}: cannot write into it "
                          f"({exc.strerror or type(exc).__name__})") from None
    finally:
        os.close(fd)
        Path(probe).unlink(missing_ok=True)
    free = shutil.disk_usage(out).free
    if free < expected_bytes:
        raise OutputError(f"output folder {str(out)!r}: {free / 1e6:.1f} MB free on its disk, "
                          f"the result needs about {expected_bytes / 1e6:.1f} MB")
    return out


@contextmanager
def output_folder(out_dir: str | os.PathLike, *,
                  expected_bytes: int = RESULT_BASE_BYTES) -> Iterator[Path]:
    """:func:`prepare_output` for the work done inside the ``with`` block: when the block
    raises, the folders it created (still empty) are removed again."""
    out = Path(out_dir)
    first_new = None
    for folder in (out, *out.parents):
        if folder.exists():
            break
        first_new = folder
    prepare_output(out, expected_bytes=expected_bytes)
    try:
        yield out
    except BaseException:
        if first_new is not None:
            for folder in (out, *out.parents):
                try:
                    folder.rmdir()  # only an empty folder
                except OSError:
                    break
                if folder == first_new:
                    break
        raise


def write_atomic(path: str | os.PathLike, text: str | bytes) -> Path:
    """Write ``text`` to ``path`` so that readers see either the old file or the whole new one.

    The text (UTF-8; ``bytes`` are written as they are) goes to a temporary file in the same
    folder, which then replaces ``path``. The file gets the permissions of a plain
    ``open(path, "w")`` (``0o666`` less the umask), not the owner-only ``0o600`` of
    :func:`tempfile.mkstemp`.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        if isinstance(text, bytes):
            with os.fdopen(fd, "wb") as handle:
                handle.write(text)
        else:
            with os.fdopen(fd, "w", encoding="utf-8", newline="") as handle:
                handle.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def json_text(data) -> str:
    """Stable JSON (sorted keys, NaN written as null) for summaries."""
    def clean(value):
        if isinstance(value, dict):
            return {str(k): clean(v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [clean(v) for v in value]
        if isinstance(value, (np.floating, float)):
            value = float(value)
            return value if np.isfinite(value) else None
        if isinstance(value, np.integer):
            return int(value)
        if isinstance(value, np.bool_):
            return bool(value)
        return value
    return json.dumps(clean(data), indent=2, sort_keys=True) + "\n"


def table_csv(table: dict[str, np.ndarray], columns: list[str] | None = None) -> str:
    """CSV text of a table of equal-length columns (``repr``-exact floats)."""
    columns = list(table) if columns is None else columns
    lengths = {c: len(np.asarray(table[c])) for c in columns}
    if len(set(lengths.values())) > 1:  # zip() below would silently drop the extra rows
        raise ValueError(f"table columns differ in length: {lengths}")
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(columns)
    data = [np.asarray(table[c]) for c in columns]
    for row in zip(*data):
        writer.writerow([repr(float(v)) if isinstance(v, (float, np.floating)) else v
                         for v in row])
    return buffer.getvalue()


@dataclass
class SimulationResult:
    """Outcome of one simulation.

    Attributes
    ----------
    timeseries : dict of str to numpy.ndarray
        Columns as documented in :mod:`vehicle_models.run.recording` (SI units).
    summary : dict
        Status, indicators and the resolved parameters (docs/results.md).
    """

    timeseries: dict[str, np.ndarray]
    summary: dict = field(default_factory=dict)

    @property
    def status(self) -> str:
        """``ok``, ``derailed`` or ``diverged``."""
        return self.summary["status"]

    @property
    def columns(self) -> list[str]:
        """Column names of the time-series table."""
        return list(self.timeseries)

    def __getitem__(self, column: str) -> np.ndarray:
        return self.timeseries[column]

    def write(self, out_dir: str | os.PathLike) -> Path:
        """Write ``summary.json`` and ``timeseries.csv`` into ``out_dir`` (atomically each).

        Raises
        ------
        OutputError
            The folder is a file, cannot be created or written to, or its disk is full.
        """
        csv_text = table_csv(self.timeseries)
        out = prepare_output(out_dir, expected_bytes=len(csv_text) + RESULT_BASE_BYTES)
        try:
            write_atomic(out / "timeseries.csv", csv_text)
            write_atomic(out / "summary.json", json_text(self.summary))
        except OSError as exc:
            raise OutputError.of(exc, f"output folder {str(out)!r}: cannot write the result "
                              f"({exc.strerror or type(exc).__name__})") from None
        return out

    def plot(self, path: str | os.PathLike | None = None, *, columns: list[str] | None = None):
        """Plot the main time series (see :func:`studies.plotting.plot_timeseries`)."""
        from studies.plotting import plot_timeseries
        return plot_timeseries(self, path=path, columns=columns)
