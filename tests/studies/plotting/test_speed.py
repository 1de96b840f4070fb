"""Plots an engineer reads at a glance (issue 13): the speed-limit figure of ``steering_wear``."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from studies.catalogue.steering_wear import LIMIT_WORDS
from studies.plotting import LIMIT_MARKERS, plot_speed_limits, speed_limit_figure

SPEEDS = [50.0, 90.0, 130.0, 170.0]


def _inputs():
    """Three configurations whose safety limits coincide (141.25 km/h, as measured once), one
    limit above the grid and one below it."""
    curves = {name: {f"{name}, flange": (SPEEDS, [k + 0.01 * v for v in SPEEDS]),
                     f"{name}, tread": (SPEEDS, [0.5 * k + 0.01 * v for v in SPEEDS])}
              for k, name in enumerate(("standard", "self_steering", "forced"), start=1)}

    def found(v, bound="found"):
        return {"speed_kmh": v, "bound": bound}

    limits = {name: {"safety": found(141.25), "wear": found(70.0 + 10 * k),
                     "wear_fixed": found(None, "below grid"), "comfort": found(83.75)}
              for k, name in enumerate(curves)}
    limits["forced"]["comfort"] = found(170.0, "above grid")
    return curves, limits


def _limit_artists(fig) -> dict:
    return {line.get_gid(): line for ax in fig.axes for line in ax.get_lines()
            if (line.get_gid() or "").startswith("limit:")}


def test_every_configuration_and_limit_kind_has_its_own_labelled_marker():
    """One artist per configuration x kind (3 x 4), each labelled with its configuration, the
    kind's words and its speed; coinciding limits (the three safety limits at 141.25 km/h)
    are drawn at the same speed but at different heights, one colour per configuration and
    one marker per kind, so each stays visible."""
    curves, limits = _inputs()
    fig = speed_limit_figure(curves, limits, criteria=LIMIT_WORDS, ylabel="wear [mm]",
                             title="t", levels=[(1.8, "level")], speed_range=(50.0, 170.0))
    try:
        artists = _limit_artists(fig)
        assert set(artists) == {f"limit:{n}:{k}" for n in limits for k in LIMIT_WORDS}
        for gid, line in artists.items():
            _, name, kind = gid.split(":")
            label = line.get_label()
            assert label.startswith(f"{name}: {LIMIT_WORDS[kind]} ") and label.endswith("km/h")
            assert line.get_marker() == LIMIT_MARKERS[kind]
        safety = [artists[f"limit:{n}:safety"] for n in limits]
        assert {float(line.get_xdata()[0]) for line in safety} == {141.25}
        heights = [float(line.get_ydata()[0]) for line in safety]
        assert len(set(heights)) == 3 and np.ptp(heights) > 0.3  # apart, not on one another
        assert len({line.get_color() for line in safety}) == 3
        texts = [t.get_text() for t in fig.axes[1].texts]
        assert texts.count("141.2") == 3 and "< 50" in texts and ">= 170" in texts
        assert artists["limit:forced:comfort"].get_label() == (
            "forced: comfort (0.8 m/s2) >= 170 km/h")
    finally:
        plt.close(fig)


def test_the_picture_is_written(tmp_path):
    curves, limits = _inputs()
    path = plot_speed_limits(curves, limits, criteria=LIMIT_WORDS, ylabel="wear [mm]",
                             title="t", path=tmp_path / "limits.png")
    assert path.stat().st_size > 10_000
