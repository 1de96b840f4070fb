"""Worn-band geometry (contact.wear.worn_band): patch width, flange thickness loss."""

from __future__ import annotations

import math

import pytest

from contact.wear import contact_patch_width, flange_thickness_loss


def test_flange_thickness_loss():
    """Reference: geometry of a face inclined at gamma to the horizontal: a normal layer h moves
    it horizontally by h / sin(gamma); at 90 deg the two are equal."""
    assert flange_thickness_loss(1e-3, math.radians(90.0)) == pytest.approx(1e-3, rel=1e-14)
    assert flange_thickness_loss(1e-3, math.radians(70.0)) == pytest.approx(
        1e-3 / 0.9396926, rel=1e-6)


def test_contact_patch_width_of_circle_and_ellipse():
    """Reference: geometry of the ellipse A = pi a b: a circle of radius 5 mm (A = 78.54 mm^2,
    a/b = 1) is 10 mm wide; an ellipse a = 6 mm, b = 4 mm (a/b = 1.5) is 8 mm wide."""
    assert contact_patch_width(math.pi * 25e-6, 1.0) == pytest.approx(0.010, rel=1e-12)
    assert contact_patch_width(math.pi * 24e-6, 1.5) == pytest.approx(0.008, rel=1e-12)
    assert contact_patch_width(0.0, 1.5) == 0.0
