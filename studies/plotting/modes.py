"""Modes of the linearised vehicle: mode shapes (projected views and bars), a contact sheet of
images, the root locus."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from studies.plotting.labels import column_label


def _projected(ax, triangles: dict, axes: tuple[int, int], *, grey: bool, alpha: float):
    from matplotlib.collections import PolyCollection

    pts = triangles["points"][:, :, list(axes)]
    colors = triangles["colors"][:, 0, :].copy()
    if grey:
        colors[:, :3] = 0.7
    colors[:, 3] = alpha
    ax.add_collection(PolyCollection(pts, facecolors=colors, edgecolors="none"))


def plot_mode_shape(undeformed: dict, deformed: dict, *, title: str,
                    path: str | os.PathLike, size_px: tuple[int, int] = (1200, 800),
                    shape: dict | None = None, scale_text: str | None = None):
    """Picture of a mode shape: the deformed vehicle over the undeformed one (grey ghost).

    Three views from the triangles of Exudyn's graphics data: an oblique 3D view, the top view
    (lateral exaggerated) and the view from behind, each with the undeformed vehicle as a grey
    ghost; with ``shape``, a bar chart of each coordinate's modal amplitude (relative to the
    largest) and phase.

    Parameters
    ----------
    undeformed, deformed : dict
        ``points`` (n, 3, 3) [m] and ``colors`` (n, 3, 4), from
        :func:`vehicle_models.linear.mode_shapes.mode_shape_triangles`.
    title : str
    path : path
        PNG file, written at exactly ``size_px`` pixels.
    size_px : (int, int)
        Width and height [px].
    shape : dict of str to complex, optional
        Mode shape by coordinate name (``body.y``, ``ws1.yaw``, ...) for the bar chart.
    scale_text : str, optional
        The exaggeration of the drawing, stated under the title.
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    dpi = 100
    fig = plt.figure(figsize=(size_px[0] / dpi, size_px[1] / dpi), dpi=dpi)
    rows = 3 if shape else 2
    grid = fig.add_gridspec(rows, 2, width_ratios=[1.6, 1.0],
                            height_ratios=[1.0, 1.0, 0.9][:rows])
    ax3 = fig.add_subplot(grid[:2, 0], projection="3d")
    for tri, grey, alpha in ((undeformed, True, 0.2), (deformed, False, 0.6)):
        colors = tri["colors"][:, 0, :].copy()
        if grey:
            colors[:, :3] = 0.7
        colors[:, 3] = alpha
        ax3.add_collection3d(Poly3DCollection(tri["points"], facecolors=colors,
                                              edgecolors="none"))
    allpts = np.concatenate([undeformed["points"], deformed["points"]]).reshape(-1, 3)
    lo, hi = allpts.min(axis=0), allpts.max(axis=0)
    for setter, a, b in zip((ax3.set_xlim, ax3.set_ylim, ax3.set_zlim), lo, hi):
        setter(a, b)
    ax3.set_box_aspect(tuple(np.maximum(hi - lo, 1e-3)), zoom=1.15)
    ax3.view_init(elev=25, azim=-35)
    ax3.set_axis_off()
    top = fig.add_subplot(grid[0, 1])
    rear = fig.add_subplot(grid[1, 1])
    for ax, axes, xlabel, ylabel in ((top, (0, 1), "x [m]", "y [m] (exaggerated)"),
                                     (rear, (1, 2), "y [m]", "z [m]")):
        _projected(ax, undeformed, axes, grey=True, alpha=0.35)
        _projected(ax, deformed, axes, grey=False, alpha=0.6)
        ax.set_xlim(lo[axes[0]] - 0.3, hi[axes[0]] + 0.3)
        ax.set_ylim(lo[axes[1]] - 0.3, hi[axes[1]] + 0.3)
        ax.set_xlabel(xlabel, fontsize=8)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    top.set_title("top view", fontsize=9)
    rear.set_title("from behind", fontsize=9)
    rear.set_aspect("equal", adjustable="datalim")
    if shape:
        _mode_bars(fig.add_subplot(grid[2, :]), shape)
    fig.suptitle(title + (f"\n{scale_text}" if scale_text else ""), fontsize=10)
    fig.savefig(Path(path), dpi=dpi)
    plt.close(fig)
    return Path(path)


def _mode_bars(ax, shape: dict) -> None:
    """Bars of each coordinate's modal amplitude (relative to the largest; angles [rad] taken
    as they are, i.e. with a 1 m lever) and its phase [deg] written above the bar
    (coordinates under 1 % of the largest left out)."""
    names = [n for n in shape if n.rsplit(".", 1)[-1] in ("y", "roll", "yaw")]
    amplitude = np.array([abs(shape[n]) for n in names])
    if not names or amplitude.max() <= 0.0:
        ax.set_axis_off()
        return
    keep = amplitude >= 0.01 * amplitude.max()
    names = [n for n, k in zip(names, keep) if k]
    amplitude = amplitude[keep] / amplitude.max()
    phase = np.degrees([np.angle(shape[n]) for n in names])
    x = np.arange(len(names))
    ax.bar(x, amplitude, color=["C3" if abs(p) > 90.0 else "C0" for p in phase])
    for xi, a, p in zip(x, amplitude, phase):
        ax.text(xi, a + 0.02, f"{p:+.0f} deg", ha="center", va="bottom", fontsize=6)
    ax.set_xticks(x)
    ax.set_xticklabels([column_label(n)[0].replace(" (leading)", "") for n in names],
                       rotation=30, ha="right", fontsize=6)
    ax.set_ylim(0.0, 1.2)
    ax.set_ylabel("relative amplitude [-]", fontsize=7)
    ax.set_title("modal amplitude per body and phase against the mode's reference coordinate "
                 "(0 deg; red: more than 90 deg away)", fontsize=8)
    ax.tick_params(axis="y", labelsize=7)


def contact_sheet(images: Sequence[str | os.PathLike], *, path: str | os.PathLike,
                  columns: int = 4, tile_px: tuple[int, int] = (600, 400)):
    """Tile PNG images into one picture (row by row)."""
    import matplotlib.image as mpimg

    rows = max(1, -(-len(images) // columns))
    dpi = 100
    fig, axes = plt.subplots(rows, columns, figsize=(columns * tile_px[0] / dpi,
                                                     rows * tile_px[1] / dpi), dpi=dpi,
                             squeeze=False)
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, image in zip(axes.flat, images):
        ax.imshow(mpimg.imread(str(image)))
    fig.subplots_adjust(left=0, right=1, top=1, bottom=0, wspace=0.01, hspace=0.01)
    fig.savefig(Path(path), dpi=dpi)
    plt.close(fig)
    return Path(path)


def plot_root_locus(locus: dict, *, path: str | os.PathLike, title: str):
    """Damping ratio and frequency of modes against speed (one marker colour per mode index).

    Parameters
    ----------
    locus : dict
        Columns ``speed_kmh``, ``mode`` (index, frequency order), ``frequency_hz``,
        ``damping_ratio``.
    """
    v = np.asarray(locus["speed_kmh"])
    mode = np.asarray(locus["mode"])
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for i in np.unique(mode):
        sel = mode == i
        ax1.plot(v[sel], np.asarray(locus["damping_ratio"])[sel], "o-", ms=3, lw=0.8,
                 label=f"mode {i}")
        ax2.plot(v[sel], np.asarray(locus["frequency_hz"])[sel], "o-", ms=3, lw=0.8)
    ax1.axhline(0.0, color="red", lw=1.0)
    ax1.set_ylabel("damping ratio [-]")
    ax1.set_ylim(-0.3, 1.05)
    ax2.set_ylabel("frequency [Hz]")
    ax2.set_xlabel("speed [km/h]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    ax1.legend(fontsize=6, ncol=4)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(Path(path), dpi=110)
    plt.close(fig)
    return Path(path)
