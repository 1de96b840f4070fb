"""The compact time series of a case: down-sampled and narrowed (:func:`compact_series`),
written as a deterministic ``.npz`` (:func:`series_npz_bytes`) and read back
(:func:`load_series`)."""

from __future__ import annotations

import io
import os
import zipfile
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from studies.sweep.records import series_path

SERIES_KEY = "_timeseries"
"""Key under which a runner may return a compact time series (dict of arrays) with its
summary; the sweep moves it into ``cases/<case_id>.npz``."""

DOUBLE_COLUMNS = ("t", "s")
"""Time-series columns kept in float64 (time and station need more than float32's 7 digits
over a long run); all others are stored as float32."""


def compact_series(table: Mapping[str, np.ndarray], step_s: float,
                   columns: Sequence[str] | None = None) -> dict[str, np.ndarray]:
    """Down-sample a time-series table to about ``step_s`` and narrow its floats.

    Every k-th sample is kept, k = round(step_s / recorded step) (at least 1; no filtering:
    use the full series for maxima), and the last one. ``t`` and ``s`` stay float64, other columns become
    float32 (relative precision 6e-8, ample for forces, displacements and angles).

    Raises
    ------
    KeyError
        A requested column is not in the table.
    ValueError
        ``step_s`` is not positive.
    """
    if not (step_s is not None and step_s > 0.0):
        raise ValueError(f"series_step_s: expected a positive number [s], got {step_s!r}")
    names = list(table) if columns is None else list(columns)
    missing = [c for c in names if c not in table]
    if missing:
        raise KeyError(f"series column(s) not in the time series: {', '.join(missing)}")
    t = np.asarray(table["t"], dtype=float)
    stride = 1
    if len(t) > 1:
        recorded = float(np.median(np.diff(t)))
        if recorded > 0.0:
            stride = max(1, int(round(step_s / recorded)))
    keep = ["t", *[c for c in names if c != "t"]] if "t" in table else names
    rows = np.arange(0, len(t), stride)
    if len(t) and rows[-1] != len(t) - 1:  # the run's last instant, whatever the stride
        rows = np.append(rows, len(t) - 1)
    return {c: np.ascontiguousarray(np.asarray(table[c])[rows],
                                    dtype=np.float64 if c in DOUBLE_COLUMNS else np.float32)
            for c in keep}


def series_npz_bytes(series: Mapping[str, np.ndarray]) -> bytes:
    """A ``.npz`` archive (deflate) of ``series``, byte-identical for identical arrays.

    Layout (few archive members, so that the per-column overhead stays small): the float64
    columns under their own names (``t``, ``s``), all other columns stacked into one float32
    array ``float32_values`` (one row per column) named by the string array
    ``float32_columns``. Unlike :func:`numpy.savez_compressed` no clock time is stored.
    :func:`load_series` turns it back into a dict of columns.
    """
    wide = {k: np.asarray(v) for k, v in series.items() if np.asarray(v).dtype == np.float64}
    narrow = [k for k in series if k not in wide]
    members = dict(wide)
    if narrow:
        members["float32_columns"] = np.asarray(narrow, dtype=str)
        members["float32_values"] = np.stack([np.asarray(series[k], dtype=np.float32)
                                              for k in narrow])
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED,
                         compresslevel=9) as archive:
        for name, values in members.items():
            array = io.BytesIO()
            np.lib.format.write_array(array, np.ascontiguousarray(values), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, array.getvalue(), compresslevel=9)
    return buffer.getvalue()


def load_series(out_dir: str | os.PathLike, case_id: str) -> dict[str, np.ndarray]:
    """The compact time series of a finished case (``cases/<case_id>.npz``): a dict of
    columns, ``t`` first (float64 ``t`` and ``s``, float32 for the others)."""
    with np.load(series_path(Path(out_dir), case_id), allow_pickle=False) as data:
        out = {name: data[name] for name in data.files
               if name not in ("float32_columns", "float32_values")}
        if "float32_columns" in data.files:
            values = data["float32_values"]
            out.update({str(name): values[i] for i, name in enumerate(data["float32_columns"])})
    return out
