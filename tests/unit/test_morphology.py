"""The virtual promastigote's undeformed geometry: the paper's cell and mesh sizes."""

import numpy as np
import pytest

from leishsim.swimmer.morphology import Morphology


def test_default_cell_has_the_papers_dimensions_and_element_counts():
    cell = Morphology()
    body, flagellum = cell.body_mesh(), cell.flagellum_mesh()
    assert len(body.faces) == 320
    assert len(flagellum.faces) == 324
    np.testing.assert_allclose(body.vertices.min(axis=0), [-1.1, -0.175, -0.175], atol=1e-12)
    np.testing.assert_allclose(body.vertices.max(axis=0)[0], 0.0, atol=1e-12)  # anterior pole at x0
    np.testing.assert_allclose(flagellum.vertices[:, 0].min(), 0.01, atol=1e-12)
    np.testing.assert_allclose(flagellum.vertices[:, 0].max(), 1.3, atol=1e-12)
    np.testing.assert_allclose(np.abs(flagellum.vertices[:, 1:]).max(), 0.015, atol=1e-12)


def test_body_and_flagellum_do_not_touch():
    cell = Morphology()
    body, flagellum = cell.body_mesh(), cell.flagellum_mesh()
    # the flagellum starts beyond the body's extent along x1
    assert flagellum.vertices[:, 0].min() - body.vertices[:, 0].max() >= cell.flagellum_base_gap - 1e-12


@pytest.mark.parametrize("field, value", [("body_length", 0.0), ("flagellum_diameter", -1.0),
                                          ("flagellum_base_gap", -0.1)])
def test_invalid_morphology_is_refused(field, value):
    with pytest.raises(ValueError, match=field):
        Morphology(**{field: value})
