"""The sea surface of a video: the height-field patch around the ship and its elevations.

Coordinates are the record's earth frame (z up, z = 0 the calm surface); the elevation is that of
:class:`mjship.waves.Sea`, evaluated as one complex matrix product a frame (separable in x and y;
see docs/theory/rendering.md).
"""
from __future__ import annotations

import warnings

import numpy as np

SEA_RESOLUTION = 61    # height-field nodes a side at most: 61^2 uploads in ~6 ms CPU (121^2: ~27)


def _sea_patch_geometry(ship, sea, resolution):
    """Half-size [m] and node count of the sea height field around the ship.

    The patch spans three ship lengths so the camera sees sea around the hull (beyond it, the
    flat far-ocean box fades into the fog); the node spacing resolves the hull length in ~20
    cells and the shortest significant wave in ~6 cells, capped at ``resolution`` nodes a side:
    the height field is re-uploaded every frame at a cost proportional to its node count
    (llvmpipe, 640x480: ~6 ms CPU a frame for 61 a side, ~27 ms for 121).
    """
    L = max(float(ship.length), float(ship.beam), 1e-3)
    half = 1.5 * L
    spacing = L / 20.0
    if sea is not None and np.size(sea.k):
        a = np.asarray(sea.amplitude, float)
        k = np.asarray(sea.k, float)
        significant = a >= 0.05 * a.max()
        lam_min = 2 * np.pi / k[significant].max()
        spacing = min(spacing, lam_min / 6.0)
    n = int(np.clip(np.ceil(2 * half / spacing) + 1, 41, resolution)) | 1  # odd: centre node
    if sea is not None and np.size(sea.k) and lam_min < 2 * (2 * half / (n - 1)):
        warnings.warn(f"waves down to {lam_min:.3g} m are drawn on a {2 * half / (n - 1):.3g} m "
                      "grid, below two nodes a wavelength: the shortest ones alias "
                      "(raise sea_resolution)", stacklevel=3)
    return half, n


def _sea_amplitude_bound(sea):
    """Height range the field can show: the sum of amplitudes, but no more than 4.5 standard
    deviations (exceeded with probability ~1e-5 for a Gaussian sea; the rest is clipped)."""
    if sea is None or not np.size(sea.amplitude):
        return 0.0
    a = np.asarray(sea.amplitude, float)
    return float(min(a.sum(), 4.5 * np.sqrt(0.5 * np.sum(a ** 2))))


class SeaSurface:
    """Height-field data of the sea on a square patch centred near the ship.

    Coordinates are those of the record (the Sea knows its own frame speed). The elevation
    separates in x and y, one complex (n x J)(J x n) product a frame instead of n^2 J cosines
    (docs/theory/rendering.md; checked against Sea.elevation in the tests).

    Parameters
    ----------
    sea : mjship.waves.Sea or None
        The record's sea; None for calm water.
    half : float
        Half-size of the square patch [m].
    n : int
        Nodes a side.
    height_range : float
        Elevation drawn at the top of the field [m]; 0 draws a flat field.
    """

    def __init__(self, sea, half, n, height_range):
        self.sea, self.half, self.n = sea, half, n
        self.range = height_range
        u = np.linspace(-half, half, n)
        self.spacing = u[1] - u[0]
        if sea is not None:
            b = np.asarray(sea.direction, float)
            self._kx = np.asarray(sea.k, float) * np.cos(b)
            self._ky = np.asarray(sea.k, float) * np.sin(b)
            self._ex = np.exp(1j * np.outer(u, self._kx))     # (n, J) along x (columns)
            self._ey = np.exp(1j * np.outer(u, self._ky))     # (n, J) along y (rows)

    def centre(self, x, y):
        """Patch centre for a ship at (x, y): snapped to the grid so the mesh does not swim.

        Parameters
        ----------
        x, y : float
            Ship position in the earth frame [m].

        Returns
        -------
        (cx, cy) : patch centre [m], a multiple of the node spacing
        """
        return np.round(x / self.spacing) * self.spacing, np.round(y / self.spacing) * self.spacing

    def elevation(self, cx, cy, t):
        """Sea elevation at the nodes of the patch.

        Parameters
        ----------
        cx, cy : float
            Patch centre in the earth frame [m].
        t : float
            Record time [s].

        Returns
        -------
        numpy.ndarray
            (n * n,) elevations [m], row-major with rows along y (MuJoCo's layout: row 0 at -y,
            column 0 at -x).
        """
        if self.sea is None:
            return np.zeros(self.n * self.n)
        sea = self.sea
        c = np.asarray(sea.amplitude, float) * np.exp(
            1j * (np.asarray(sea.phase, float) - np.asarray(sea.encounter_omega, float) * t
                  + self._kx * cx + self._ky * cy))
        # einsum's own loop, not BLAS: a multithreaded OpenBLAS product while llvmpipe's threads
        # rasterise spins for ~10 ms instead of ~0.5 ms (and can hang across a fork)
        eta = np.einsum("yj,xj->yx", self._ey * c, self._ex).real * float(sea.ramp_factor(t))
        return eta.ravel()

    def hfield_data(self, cx, cy, t):
        """Normalised height-field data for MuJoCo.

        Parameters
        ----------
        cx, cy : float
            Patch centre in the earth frame [m].
        t : float
            Record time [s].

        Returns
        -------
        numpy.ndarray
            (n * n,) float32 heights in [0, 1]; 0.5 is the calm level z = 0, 0 and 1 are
            -/+ ``height_range`` (clipped beyond).
        """
        if self.range <= 0:
            return np.full(self.n * self.n, 0.5, np.float32)
        eta = self.elevation(cx, cy, t)
        return np.clip(0.5 + 0.5 * eta / self.range, 0.0, 1.0).astype(np.float32)
