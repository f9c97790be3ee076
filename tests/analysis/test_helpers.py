"""The shared helpers of thesislib.analysis against hand computations."""

import math

import numpy as np
import pytest

from thesislib.analysis import frame_index, velocity
from thesislib.analysis.ch04 import froude_profile
from thesislib.materials import GLASS_CONE


def test_velocity_is_hu_over_h_and_zero_on_dry_cells():
    h = np.array([0.0, 1e-6, 2e-3, 5e-3])
    hu = np.array([0.0, 1e-7, 1e-4, 2.5e-4])
    u = velocity(h, hu, h_dry=1e-5)
    assert u.tolist() == [0.0, 0.0, 1e-4 / 2e-3, 2.5e-4 / 5e-3]


def test_froude_number_of_a_uniform_layer():
    # Fr = |u| / sqrt(g h cos zeta): h = 2 mm moving at 0.1 m/s (either direction)
    h = np.array([2e-3, 2e-3, 0.0])
    hu = np.array([2e-4, -2e-4, 0.0])
    F = froude_profile(h, hu, GLASS_CONE, h_dry=1e-5)
    expected = 0.1 / math.sqrt(GLASS_CONE.g * math.cos(GLASS_CONE.zeta) * 2e-3)
    assert F[:2] == pytest.approx([expected, expected], rel=1e-15)
    assert math.isnan(F[2])


def test_frame_index_finds_output_times_and_names_them_otherwise():
    d = {"t": np.array([0.0, 20.0, 20.3, 105.3])}
    assert frame_index(d, 20.3) == 2
    assert frame_index(d, 105.3 + 1e-5) == 3
    with pytest.raises(ValueError, match="no output at t = 50"):
        frame_index(d, 50.0)
