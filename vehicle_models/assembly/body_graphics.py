"""Exudyn graphics of the bodies, for pictures only (no influence on the dynamics).

The parameter sets hold no drawing dimensions, so the shapes are derived from the layout:
the car body spans the bogie pivots plus the semi-wheelbase and 2 m at each end, is as wide as
its supports plus 1 m and 2.8 m high from just above the secondary springs; a bogie frame spans
the wheelbase plus 1 m and the axlebox springs plus 0.4 m; a wheelset is an axle with two wheels
of the rolling radius at the contact points.
"""

from __future__ import annotations

import functools

import exudyn.graphics as graphics

BODY_COLOR = [0.45, 0.6, 0.8, 1.0]
FRAME_COLOR = [0.9, 0.55, 0.2, 1.0]
WHEELSET_COLOR = [0.3, 0.3, 0.3, 1.0]


def car_body_graphics(vehicle: dict) -> list:
    """Box of the car body in its centre-of-mass frame."""
    bogies = vehicle["bogies"]
    sec = vehicle["secondary_suspension"]
    length = 2.0 * (bogies["semi_distance"] + bogies["semi_wheelbase"]) + 4.0
    width = 2.0 * sec["lateral_semi_spacing"] + 1.0
    bottom = sec["height"] + 0.15 - vehicle["car_body"]["cg_height"]
    height = 2.8
    return [graphics.Brick(centerPoint=[0.0, 0.0, bottom + 0.5 * height],
                           size=[length, width, height], color=BODY_COLOR)]


def frame_graphics(vehicle: dict) -> list:
    """Flat box of a bogie frame in its centre-of-mass frame."""
    length = 2.0 * vehicle["bogies"]["semi_wheelbase"] + 1.0
    width = 2.0 * vehicle["primary_suspension"]["lateral_semi_spacing"] + 0.4
    return [graphics.Brick(centerPoint=[0.0, 0.0, 0.0], size=[length, width, 0.3],
                           color=FRAME_COLOR)]


def wheelset_graphics(vehicle: dict, contact_half_distance: float) -> list:
    """Axle and two wheels (axle along body y) in the wheelset frame."""
    return list(_wheelset_shapes(float(vehicle["wheelset"]["rolling_radius"]),
                                 float(contact_half_distance)))


@functools.lru_cache(maxsize=16)
def _wheelset_shapes(radius: float, e: float) -> tuple:
    """The wheelset's shapes, built once per size and process (tessellating the cylinders of
    four wheelsets took half of a model build, 0.19 of 0.36 s under cProfile; Exudyn copies
    the shapes into each body)."""
    shapes = [graphics.Cylinder(pAxis=[0.0, -e, 0.0], vAxis=[0.0, 2.0 * e, 0.0], radius=0.08,
                                color=WHEELSET_COLOR, nTiles=12)]
    for side in (1.0, -1.0):
        shapes.append(graphics.Cylinder(pAxis=[0.0, side * e - 0.065, 0.0], vAxis=[0.0, 0.13, 0.0],
                                        radius=radius, color=WHEELSET_COLOR, nTiles=24))
    return tuple(shapes)
