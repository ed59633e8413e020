"""The compiled double-precision sea kernels (mjship.waves._kernels) against the numpy
evaluation: elevation, dynamic pressure and the combined call, deep and finite depth, every
stretching, a moving frame and a ramp, to 1e-12 of the field's largest value."""

import numpy as np
import pytest

from mjship.waves import sea as sea_mod
from mjship.waves.sea import Sea

kern = pytest.importorskip("mjship.waves._kernels")


def _sea(depth, stretching, frame_speed=0.0):
    rng = np.random.default_rng(7)
    n = 150
    w = rng.uniform(0.3, 3.0, n)
    return Sea(rng.uniform(0, 0.3, n), w, direction=rng.uniform(0, 2 * np.pi, n),
               phase=rng.uniform(0, 2 * np.pi, n), depth=depth, ramp=20.0,
               frame_speed=frame_speed, stretching=stretching)


def _points(n=1500):
    rng = np.random.default_rng(3)
    return rng.uniform(-150, 150, n), rng.uniform(-40, 40, n), rng.uniform(-30, 2.0, n)


def _numpy(monkeypatch, fn):
    with monkeypatch.context() as m:
        m.setattr(sea_mod, "_KERNELS", [None])
        return fn()


def _close(fast, exact):
    fast, exact = np.asarray(fast), np.asarray(exact)
    assert np.all(np.isfinite(fast))
    scale = np.abs(exact).max()
    assert np.abs(fast - exact).max() <= 1e-12 * scale, np.abs(fast - exact).max() / scale


def test_kernels_in_use():
    assert sea_mod._kernels() is kern or sea_mod._kernels() is None


@pytest.mark.parametrize("depth", [np.inf, 40.0, 8.0])
@pytest.mark.parametrize("stretching", ["none", "wheeler", "vertical"])
@pytest.mark.parametrize("t", [12.3, 7.5, 10800.0])
def test_compiled_equals_numpy(monkeypatch, depth, stretching, t):
    if sea_mod._kernels() is None:
        pytest.skip("numba unavailable or MJSHIP_NO_NUMBA=1")
    sea = _sea(depth, stretching, frame_speed=2.0 if t == 7.5 else 0.0)
    x, y, z = _points()
    if np.isfinite(depth):
        z = np.maximum(z, -depth)
    for name, fn in (("elevation", lambda: sea.elevation(x, y, t)),
                     ("pressure", lambda: sea.pressure(x, y, z, t)),
                     ("combined", lambda: sea.elevation_and_pressure(x, y, z, t)),
                     ("wet_only", lambda: sea.elevation_and_pressure(x, y, z, t, wet_only=True))):
        fast, exact = fn(), _numpy(monkeypatch, fn)
        if isinstance(fast, tuple):
            for f, e in zip(fast, exact):
                _close(f, e)
        else:
            _close(fast, exact)


def test_cos_exp_accuracy():
    rng = np.random.default_rng(0)
    th = np.concatenate([rng.uniform(-1e5, 1e5, 50000), rng.uniform(-4, 4, 50000),
                         np.arange(-8, 9) * np.pi / 4])
    out = np.empty_like(th)
    kern.vcos(th, out)
    assert np.abs(out - np.cos(th)).max() < 5e-16
    x = np.concatenate([rng.uniform(-700, 700, 50000), rng.uniform(-1, 1, 50000), [0.0]])
    kern.vexp(x, out[:x.size])
    assert np.abs(out[:x.size] / np.exp(x) - 1).max() < 5e-16


def test_shapes_and_empty():
    sea = _sea(np.inf, "wheeler")
    x, y, z = _points(600)
    e2, p2 = sea.elevation_and_pressure(x.reshape(20, 30), y.reshape(20, 30), z.reshape(20, 30),
                                        3.0, wet_only=True)
    assert e2.shape == p2.shape == (20, 30)
    e0, p0 = sea.elevation_and_pressure(x[:0], y[:0], z[:0], 3.0, wet_only=True)
    assert e0.shape == p0.shape == (0,)
    assert sea.elevation(1.0, 2.0, 0.0).shape == ()
