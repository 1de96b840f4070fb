"""Profile pairs placed on the track (contact.contact_geometry.pair), and the shared pairs of
the contact geometry tests: the shipped S1002 / UIC60 1:40 and circular rails."""

from __future__ import annotations

import numpy as np
import pytest

from contact.contact_geometry import contact_pair
from contact.profiles import profile_from_points
from studies.profile_files import load_profile

E, NU = 2.1e11, 0.28
STANDARD = dict(track_gauge=1.435, gauge_height=0.014, rail_inclination=0.025,
                flange_back_spacing=1.360, nominal_radius=0.46)


def _rail_circle(radius, *, half_width=0.030, depth=0.025, steep=10.0, step=1e-4):
    """Upright rail: circular crown over +-half_width, then sides of slope ``steep``."""
    u = np.arange(-half_width, half_width + step / 2, step)
    z = radius - np.sqrt(radius ** 2 - u ** 2)
    z_edge = z[0]
    side = np.linspace(0.0, (depth - z_edge) / steep, 50)[1:]
    y = np.concatenate([-half_width - side[::-1], u, half_width + side])
    zz = np.concatenate([z_edge + steep * side[::-1], z, z_edge + steep * side])
    return profile_from_points(y, zz, kind="rail", units="m", name="circle rail")


@pytest.fixture(scope="module")
def s1002_pair():
    return contact_pair(load_profile("S1002", kind="wheel"), load_profile("UIC60", kind="rail"),
                        **STANDARD)


def test_wheel_off_its_rail_and_the_gauge_point_name_their_parameters():
    from contact.contact_geometry import PairError, off_rail_side

    wheel, rail = load_profile("S1002", kind="wheel"), load_profile("UIC60", kind="rail")
    assert off_rail_side(contact_pair(wheel, rail, **STANDARD)) is None
    wide = contact_pair(wheel, rail, **{**STANDARD, "track_gauge": 1.7})
    assert off_rail_side(wide) == 1
    with pytest.raises(PairError, match="does not reach 50 mm") as err:
        contact_pair(wheel, rail, **{**STANDARD, "gauge_height": 0.050})
    assert err.value.parameters == ("gauge_height", "rail")
    with pytest.raises(PairError) as err:
        contact_pair(wheel, rail, **{**STANDARD, "gauge_height": 0.0})
    assert err.value.parameters == ("gauge_height",)
