"""Deterministic rail irregularities.

Each irregularity is a function of the distance ``s`` [m] along the track centreline. A
*lateral* irregularity shifts a rail sideways [m, positive to the LEFT in the running
direction, i.e. along the track frame's lateral vector]; a *vertical* one changes the height
of the rail top [m, positive UP, along the track normal]. Zero everywhere means the ideal
track described by :class:`track.Alignment`.

Shapes
------
``lateral_cosine_kink``
    One full cosine bump (a "one-cosine" kink), ``amplitude (1 - cos(2 pi (s - start) /
    length)) / 2`` for ``start <= s <= start + length`` and 0 elsewhere: continuous with a
    continuous slope, peak ``amplitude`` at the middle, area ``amplitude * length / 2``.
``periodic_dip``
    A one-cosine dip of ``depth`` and ``length`` centred on every rail joint
    ``s_k = start + k * period`` (``k`` any integer, so it repeats in both directions):
    with ``u`` the signed distance to the nearest joint,
    ``-depth (1 + cos(2 pi u / length)) / 2`` for ``|u| <= length / 2`` and 0 elsewhere; the
    rail is lowest (``-depth``) at the joint and the shape is continuous with a continuous
    slope. This equals ``-depth (1 - cos(2 pi v / length)) / 2`` with ``v = u + length / 2``
    the distance from the start of the dip.
``random``
    A realisation of a track-irregularity spectrum (:func:`track.random_irregularity`) from
    ``start`` over ``length``, lateral or vertical, reproducible from its ``seed``, faded in
    and out with half-cosine ramps over ``taper`` metres at both ends (no step where it
    begins), linearly interpolated between its samples (``step``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from . import irregularity_tables as tables_
from .irregularity_tables import dip_value, kink_value, rail_values
from .random_irregularity import random_irregularity

__all__ = ["lateral_cosine_kink", "periodic_dip", "RailIrregularities"]

_TWO_PI = 2.0 * math.pi


def _check_positive(name: str, value: float) -> float:
    value = float(value)
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return value


def _check_finite(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    return value


def _is_scalar(s: Any) -> bool:
    return isinstance(s, (float, int)) and not isinstance(s, bool)


# ---------------------------------------------------------------- public shape functions
def lateral_cosine_kink(
    s: float | np.ndarray, *, start: float, length: float, amplitude: float
) -> float | np.ndarray:
    """One-cosine lateral kink.

    Parameters
    ----------
    s : float or array_like
        Distance along the track [m].
    start : float
        Where the kink begins [m].
    length : float
        Length of the kink [m], > 0.
    amplitude : float
        Peak lateral shift [m] (at ``start + length / 2``), positive to the left.

    Returns
    -------
    float or numpy.ndarray
        ``amplitude (1 - cos(2 pi (s - start) / length)) / 2`` on
        ``start <= s <= start + length``, else 0 [m]; a float for a scalar ``s``, otherwise an
        array of the shape of ``s``.
    """
    start = _check_finite("start", start)
    length = _check_positive("length", length)
    amplitude = _check_finite("amplitude", amplitude)
    if _is_scalar(s):
        return kink_value(float(s), start, length, amplitude)
    u = np.asarray(s, dtype=float) - start
    inside = (u >= 0.0) & (u <= length)
    return np.where(inside, 0.5 * amplitude * (1.0 - np.cos(_TWO_PI * u / length)), 0.0)


def periodic_dip(
    s: float | np.ndarray, *, period: float, start: float, length: float, depth: float
) -> float | np.ndarray:
    """Vertical one-cosine dips centred on equally spaced rail joints.

    Parameters
    ----------
    s : float or array_like
        Distance along the track [m].
    period : float
        Distance between joints (rail length) [m], > 0.
    start : float
        Position of one joint [m]; the joints are at ``start + k * period`` for every
        integer ``k``.
    length : float
        Length of each dip [m], ``0 < length <= period``.
    depth : float
        Depth of each dip [m] (>= 0 lowers the rail).

    Returns
    -------
    float or numpy.ndarray
        ``-depth (1 + cos(2 pi u / length)) / 2`` for ``|u| <= length / 2``, else 0 [m],
        where ``u`` is the distance to the nearest joint (negative = rail lower); a float for
        a scalar ``s``, otherwise an array of the shape of ``s``.

    Raises
    ------
    ValueError
        If ``length > period`` (the dips would overlap) or a parameter is not finite.
    """
    period = _check_positive("period", period)
    start = _check_finite("start", start)
    length = _check_positive("length", length)
    depth = _check_finite("depth", depth)
    if length > period:
        raise ValueError(f"dip length {length} m exceeds the period {period} m")
    if _is_scalar(s):
        return dip_value(float(s), period, start, length, depth)
    d = np.asarray(s, dtype=float) - start
    u = np.abs(d - period * np.floor(d / period + 0.5))
    inside = u <= 0.5 * length
    return np.where(inside, -0.5 * depth * (1.0 + np.cos(_TWO_PI * u / length)), 0.0)


# ---------------------------------------------------------------- collection
_KINDS: dict[str, tuple[tuple[str, ...], dict[str, float]]] = {
    # type: (required parameters, optional parameters with defaults)
    "lateral_cosine_kink": (("start", "length", "amplitude"), {}),
    "periodic_dip": (("period", "length", "depth"), {"start": 0.0}),
    "random": (("direction", "spectrum", "seed", "start", "length"),
               {"step": 0.25, "min_wavelength": 1.0, "max_wavelength": 150.0, "taper": 10.0}),
}


class _Sampled:
    """A sampled irregularity: its samples, interpolated linearly (at a station by
    :func:`track.irregularity_tables.sampled_value` on the tables of :class:`RailIrregularities`,
    at many by :meth:`sample`)."""

    def __init__(self, *, direction: str, spectrum: str, seed: int, start: float, length: float,
                 step: float, min_wavelength: float, max_wavelength: float,
                 taper: float) -> None:
        if direction not in ("lateral", "vertical"):
            raise ValueError(f"direction must be 'lateral' or 'vertical', got {direction!r}")
        _check_positive("length", length)
        _check_positive("step", step)
        _, values = random_irregularity(spectrum, float(length), float(step), int(seed),
                                        min_wavelength_m=float(min_wavelength),
                                        max_wavelength_m=float(max_wavelength))
        x = np.arange(len(values)) * float(step)
        ramp = np.ones_like(x)
        if taper > 0.0:
            ramp = np.minimum(ramp, 0.5 * (1.0 - np.cos(np.pi * np.clip(x / taper, 0.0, 1.0))))
            ramp = np.minimum(ramp, 0.5 * (1.0 - np.cos(np.pi * np.clip((x[-1] - x) / taper,
                                                                          0.0, 1.0))))
        self.lateral = direction == "lateral"
        self.start = float(start)
        self.step = float(step)
        self.values = [float(v) for v in values * ramp]

    def sample(self, s: np.ndarray) -> np.ndarray:
        """The irregularity at many stations, with the operations of
        :func:`track.irregularity_tables.sampled_value` (the same floats)."""
        values = self.__dict__.get("_array")
        if values is None:
            values = self._array = np.asarray(self.values)
        u = (np.asarray(s, dtype=float) - self.start) / self.step
        i = np.floor(np.maximum(u, 0.0)).astype(int)
        valid = (u >= 0.0) & (i < len(values) - 1)
        i = np.where(valid, i, 0)
        following = np.minimum(i + 1, len(values) - 1)
        f = u - i
        return np.where(valid, values[i] * (1.0 - f) + values[following] * f, 0.0)
_SIDES = {"left": (True, False), "right": (False, True), "both": (True, True)}
_ZEROS = (0.0, 0.0, 0.0, 0.0)

#: Half-width [m] of the central differences of :meth:`RailIrregularities.slopes`.
SLOPE_STEP = 1.0e-3


class RailIrregularities:
    """Sum of deterministic irregularities on the left and right rails.

    Parameters
    ----------
    items : sequence of mapping
        Irregularities as loaded from YAML, e.g.
        ``{"type": "lateral_cosine_kink", "rail": "left" | "right" | "both", "start": s0,
        "length": L, "amplitude": a}`` or ``{"type": "periodic_dip", "rail": ...,
        "period": p, "start": s0, "length": L, "depth": d}`` (all [m]). ``rail`` defaults to
        ``"both"``, ``start`` of a ``periodic_dip`` to 0. A lateral kink shifts the rail(s)
        laterally, a dip lowers the rail top(s); irregularities on the same rail add up.
        An empty sequence means ideal rails.

    Raises
    ------
    ValueError
        For an unknown type (named in the message), an unknown rail, a missing or unexpected
        key, or an invalid parameter value.
    """

    def __init__(self, items: Sequence[Mapping[str, Any]]) -> None:
        if isinstance(items, (str, bytes, Mapping)):
            raise ValueError("items must be a list of irregularity mappings")
        compiled = []
        descriptions = []
        for index, item in enumerate(items):
            if not isinstance(item, Mapping):
                raise ValueError(f"irregularity {index} must be a mapping, got {item!r}")
            kind = item.get("type")
            if kind not in _KINDS:
                raise ValueError(
                    f"irregularity {index}: unknown irregularity type {kind!r} "
                    f"(expected one of {sorted(_KINDS)})"
                )
            required, optional = _KINDS[kind]
            allowed = {"type", "rail", *required, *optional}
            extra = set(item) - allowed
            if extra:
                raise ValueError(
                    f"irregularity {index} ({kind}): unexpected key(s) {sorted(extra)}"
                )
            missing = [k for k in required if k not in item]
            if missing:
                raise ValueError(f"irregularity {index} ({kind}): missing key(s) {missing}")
            rail = item.get("rail", "both")
            if rail not in _SIDES:
                raise ValueError(
                    f"irregularity {index} ({kind}): rail must be 'left', 'right' or 'both', "
                    f"got {rail!r}"
                )
            params = {k: item[k] for k in required}
            for k, default in optional.items():
                params[k] = item.get(k, default)
            try:
                if kind == "random":
                    sampled = _Sampled(**params)
                    left, right = _SIDES[rail]
                    compiled.append((sampled, None, left, right))
                    descriptions.append({"type": kind, "rail": rail, **params})
                    continue
                if kind == "lateral_cosine_kink":
                    lateral_cosine_kink(0.0, **params)  # validates
                    args = (float(params["start"]), float(params["length"]),
                            float(params["amplitude"]))
                    is_lateral = True
                else:
                    periodic_dip(0.0, **params)  # validates
                    args = (float(params["period"]), float(params["start"]),
                            float(params["length"]), float(params["depth"]))
                    is_lateral = False
            except (TypeError, ValueError) as exc:
                raise ValueError(f"irregularity {index} ({kind}): {exc}") from None
            left, right = _SIDES[rail]
            compiled.append((is_lateral, args, left, right))
            descriptions.append({"type": kind, "rail": rail, **params})
        self._items = tuple(compiled)
        self._descriptions = descriptions
        self._tables = self._layout()
        self._array_tables = None

    def _layout(self) -> tuple:
        """The items as the tables of :mod:`track.irregularity_tables` (lists)."""
        t: list = [[] for _ in range(8)]
        samples: list[float] = []
        for is_lateral, args, left, right in self._items:
            if args is None:  # a sampled random irregularity
                kind, lateral = tables_.SAMPLED, is_lateral.lateral
                parameters = [is_lateral.start, is_lateral.step, 0.0, 0.0]
                first, count = len(samples), len(is_lateral.values)
                samples += is_lateral.values
            else:
                kind = tables_.KINK if is_lateral else tables_.DIP
                lateral, first, count = is_lateral, 0, 0
                parameters = [*args, 0.0][:4]
            for index, value in ((tables_.KINDS, kind), (tables_.LATERAL, int(lateral)),
                                 (tables_.LEFT, int(left)), (tables_.RIGHT, int(right)),
                                 (tables_.PARAMETERS, parameters), (tables_.FIRST, first),
                                 (tables_.COUNT, count)):
                t[index].append(value)
        t[tables_.SAMPLES] = samples
        return tuple(t)

    def tables(self, *, arrays: bool = False) -> tuple:
        """The irregularities' tables (:mod:`track.irregularity_tables`): lists, or with
        ``arrays`` numpy copies (integer tables as ``int64``, the parameters ``(n, 4)``) for
        compiled code."""
        if not arrays:
            return self._tables
        if self._array_tables is None:
            integer = {tables_.KINDS, tables_.LATERAL, tables_.LEFT, tables_.RIGHT,
                       tables_.FIRST, tables_.COUNT}
            copies = [np.asarray(v, dtype=np.int64 if k in integer else float)
                      for k, v in enumerate(self._tables)]
            copies[tables_.PARAMETERS] = copies[tables_.PARAMETERS].reshape(-1, 4)
            self._array_tables = tuple(copies)
        return self._array_tables

    def __len__(self) -> int:
        return len(self._items)

    @property
    def items(self) -> list[dict[str, Any]]:
        """The irregularities with defaults filled in (copies)."""
        return [dict(d) for d in self._descriptions]

    def at(self, s: float) -> tuple[float, float, float, float]:
        """Irregularities at one station.

        Parameters
        ----------
        s : float
            Distance along the track [m].

        Returns
        -------
        tuple of 4 float
            ``(lateral_left, vertical_left, lateral_right, vertical_right)`` [m]: lateral
            shift of each rail (positive left) and change of its top height (positive up).
        """
        if not self._items:
            return _ZEROS
        return rail_values(self._tables, s)

    def slopes(self, s: float, *, step: float = SLOPE_STEP
               ) -> tuple[float, float, float, float]:
        """Derivatives along the track [m/m] of the four values of :meth:`at` at ``s`` [m]:
        central differences over ``s +- step`` [m] (exact on the linear pieces of the sampled
        irregularities; the cosine kinks and dips are smooth on this scale)."""
        if not self._items:
            return _ZEROS
        return tables_.slope_values(self._tables, s, step)

    def curvatures(self, s: float, *, step: float = SLOPE_STEP
                   ) -> tuple[float, float, float, float]:
        """Second derivatives along the track [1/m] of the four values of :meth:`at` at ``s``
        [m]: central differences over ``s +- step`` [m] (zero on the linear pieces of the
        sampled irregularities, where the slopes jump between samples)."""
        if not self._items:
            return _ZEROS
        return tables_.curvature_values(self._tables, s, step)

    def sample(self, s: float | np.ndarray) -> dict[str, np.ndarray]:
        """Irregularities at many stations.

        Parameters
        ----------
        s : float or array_like
            Distances along the track [m].

        Returns
        -------
        dict of str to numpy.ndarray
            Arrays of the shape of ``s`` [m] under the keys ``lateral_left``,
            ``vertical_left``, ``lateral_right``, ``vertical_right``.
        """
        s = np.asarray(s, dtype=float)
        out = {key: np.zeros(s.shape) for key in
               ("lateral_left", "vertical_left", "lateral_right", "vertical_right")}
        for is_lateral, args, left, right in self._items:
            if args is None:
                v = is_lateral.sample(s)
                keys = (("lateral_left", "lateral_right") if is_lateral.lateral
                        else ("vertical_left", "vertical_right"))
            elif is_lateral:
                start, length, amplitude = args
                v = lateral_cosine_kink(s, start=start, length=length, amplitude=amplitude)
                keys = ("lateral_left", "lateral_right")
            else:
                period, start, length, depth = args
                v = periodic_dip(s, period=period, start=start, length=length, depth=depth)
                keys = ("vertical_left", "vertical_right")
            if left:
                out[keys[0]] += v
            if right:
                out[keys[1]] += v
        return out

    def __repr__(self) -> str:
        return f"RailIrregularities({self._descriptions!r})"
