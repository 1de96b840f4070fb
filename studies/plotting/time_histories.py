"""Time histories: the stacked plot of a run's main columns, and pairs of columns of a table."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from studies.plotting.labels import DEFAULT_COLUMNS, column_label, mark_sections


def plot_timeseries(result, *, path: str | os.PathLike | None = None,
                    columns: Sequence[str] | None = None):
    """Stacked time histories of a :class:`studies.results.SimulationResult`.

    Engineering units (kN, mm, mrad, m/s^2), labels in words, the track's transitions and
    circular curve shaded.

    Parameters
    ----------
    result : SimulationResult
    path : path, optional
        PNG file to write; the figure is returned either way.
    columns : sequence of str, optional
        Columns to show (default: leading wheelset and body lateral acceleration, those present).

    Returns
    -------
    matplotlib.figure.Figure
    """
    columns = [c for c in (columns or DEFAULT_COLUMNS) if c in result.timeseries]
    fig, axes = plt.subplots(len(columns), 1, figsize=(9, 1.9 * len(columns) + 0.8),
                             sharex=True, squeeze=False)
    t = result["t"]
    curvature = result.timeseries.get("track.curvature")
    for i, (ax, col) in enumerate(zip(axes[:, 0], columns)):
        words, scale, unit = column_label(col)
        if curvature is not None:
            mark_sections(ax, t, curvature, legend=i == 0)
        ax.plot(t, np.asarray(result[col]) * scale, lw=1.0, color="C0")
        ax.set_title(words, fontsize=8, loc="left")
        ax.set_ylabel(f"[{unit}]", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.ticklabel_format(axis="y", useOffset=False)  # values as read, not offset + delta
        ax.grid(alpha=0.3)
        if i == 0 and curvature is not None and np.any(np.asarray(curvature) != 0.0):
            ax.legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    s = result.summary
    fig.suptitle(f"{s['parameters']['vehicle']['name']} on {s['parameters']['track']['name']}, "
                 f"{s['speed_kmh']:.0f} km/h ({s['status']})", fontsize=10)
    fig.tight_layout()
    if path is not None:
        fig.savefig(Path(path), dpi=110)
        plt.close(fig)
    return fig


def plot_time_histories(table: dict, *, pairs: Sequence[tuple[str, str]],
                        path: str | os.PathLike, title: str):
    """Pairs of time histories (e.g. two models) on shared axes, one panel per pair."""
    fig, axes = plt.subplots(len(pairs), 1, figsize=(8, 2.6 * len(pairs) + 0.6), sharex=True,
                             squeeze=False)
    for ax, (a, b) in zip(axes[:, 0], pairs):
        ax.plot(table["t"], np.asarray(table[a]) * 1e3, lw=1.4, label=a)
        ax.plot(table["t"], np.asarray(table[b]) * 1e3, "--", lw=1.2, label=b)
        ax.set_ylabel(f"{a.split('.', 1)[1]} [mm]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(Path(path), dpi=110)
    plt.close(fig)
    return Path(path)
