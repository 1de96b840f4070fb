"""Study 'modes': table and headless pictures of mode shapes."""

import matplotlib.image as mpimg
import numpy as np

from studies.catalogue.modes import mode_table
from studies.plotting import contact_sheet, plot_mode_shape
from vehicle_models.linear.mode_labels import dominant_coordinate
from vehicle_models.linear.mode_shapes import mode_shape_triangles


def test_mode_images_are_non_blank_pngs_of_the_set_size(tmp_path):
    """Requirement (issue 5): one PNG per mode of the set size, rendered with no display from
    Exudyn's graphics data, not blank (the deformed vehicle differs from the undeformed one and
    the picture has structure), plus a contact sheet; labels name the largest component's body."""
    modes, names, model = mode_table("uz_highspeed_2axle", "straight", speed_kmh=150.0,
                                     number_of_modes=3)
    images = []
    for i, mode in enumerate(modes, 1):
        undeformed, deformed = mode_shape_triangles(model, names, mode.shape)
        assert len(undeformed["points"]) > 100
        assert np.abs(deformed["points"] - undeformed["points"]).max() > 0.02
        path = plot_mode_shape(undeformed, deformed, title=mode.label,
                               path=tmp_path / f"m{i}.png", size_px=(640, 480))
        pixels = mpimg.imread(str(path))
        assert pixels.shape[:2] == (480, 640)
        assert pixels[..., :3].std() > 0.05
        images.append(path)
        top_body = dominant_coordinate(mode.energy).split(".")[0]
        assert top_body in mode.label or mode.label.startswith("bogies")
    sheet = contact_sheet(images, path=tmp_path / "sheet.png", columns=2, tile_px=(320, 240))
    assert mpimg.imread(str(sheet)).shape[:2] == (480, 640)
