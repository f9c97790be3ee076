"""Measurements of the coupling comparison (thesislib.analysis.ch05, issue 14) on synthetic
records whose answers are known exactly."""

from __future__ import annotations

import numpy as np
import pytest

from thesislib.analysis import ch05 as an5


def test_crest_concentrations_pick_the_crest_of_each_wave():
    """A sawtooth train of three waves (slow rise, steep drop at each front): phi at the crest is
    the value placed there, one per complete wave between consecutive fronts."""
    x = np.linspace(0.0, 1.0, 1001)
    lam = 0.25
    xi = np.mod(x, lam) / lam  # 0 behind a front, 1 just before the next
    h = 1e-3 + 2e-3 * xi
    phi = 0.8 - 0.3 * xi  # lowest (large-rich) at the crest
    c = an5.crest_concentrations(x, h, phi)
    assert c.size == 3  # fronts at 0.25, 0.5, 0.75 and 1: three complete waves
    crest_i = [int(np.argmax(np.where((x > a) & (x < a + lam), h, -1))) for a in (0.25, 0.5, 0.75)]
    assert np.all(np.diff(crest_i) == 250)
    np.testing.assert_array_equal(c, phi[crest_i])


def test_surface_particle_motion_known_kinematics():
    """Two particles at 0.3 m/s with an oscillating separation 0.05 (1 + 0.5 sin(2 pi t)): speed
    ratio to a 0.5 m/s wave 0.6; separation range 0.5-1.5 of the initial; NaN rows (not released
    or out of the domain) ignored."""
    t = np.arange(0.0, 4.0001, 0.01)
    x0 = 1.0 + 0.3 * t
    x1 = x0 + 0.05 * (1.0 + 0.5 * np.sin(2 * np.pi * t))
    P = np.column_stack([x0, x1])
    P[-20:] = np.nan
    m = an5.surface_particle_motion({"st_t": t, "st_particles": P}, wave_speed=0.5)
    assert m["duration"] == pytest.approx(t[-21])
    assert m["s_min"] == pytest.approx(0.5, abs=1e-3)
    assert m["s_max"] == pytest.approx(1.5, abs=1e-3)
    # the mean of the two least-squares slopes: 0.3 exactly for x0; x1 adds a small slope from the sine
    tt = t[:-20]
    extra = np.polyfit(tt, 0.025 * np.sin(2 * np.pi * tt), 1)[0] / 2
    assert m["speed"] == pytest.approx(0.3 + extra, rel=1e-12)
    assert m["speed_ratio"] == pytest.approx((0.3 + extra) / 0.5, rel=1e-12)


def test_probe_wave_pieces_match_probe_wave_amplitudes():
    t = np.linspace(0.0, 3.0, 3001)
    h = 2e-3 + 1e-3 * np.sin(2 * np.pi * 2.0 * t)
    pieces = an5.probe_wave_pieces(t, h)
    amp = an5.probe_wave_amplitudes(t, h)
    assert len(pieces) == amp.size == 4  # upward crossings of the mean at 0.5, 1, ..., 2.5 s: 4 complete waves
    np.testing.assert_array_equal(amp, [h[a:b].max() - h[a:b].min() for a, b in pieces])
