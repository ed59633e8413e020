"""Section solutions for strip theory: 2-D coefficients per station, moved to G's height.

:class:`SectionData` is a mixin of :class:`mjship.strip.strip3d.StripModel`: it solves each
distinct section once (mjship.strip.section.solve_section), maps the [sway, heave, roll]
coefficients from the waterline origin O to G's height (t_G = T^T t_O T, T = [[1, 0, zg],
[0, 1, 0], [0, 0, 1]]) and interpolates them in encounter frequency. See
docs/theory/strip_theory.md.
"""
from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

from mjship.errors import InputError
from mjship.strip.contours import contour_key


class SectionData:
    """Mixin: 2-D section solutions of a strip model.

    Needs the host's ``contours``, ``zg``, ``method``, ``n_panels``, ``rho``, ``g``, ``_solver``
    and the caches ``_cache``, ``_interp_cache``, ``_grid_range``, ``_exact_pool``.
    """

    def _solve(self, omega):
        """One 2-D solution per distinct section: stations with the same immersed contours (to
        rounding, e.g. a hull symmetric fore and aft) share one solve."""
        if self._solver is not None:
            solve = self._solver
        else:
            from mjship.strip.section import solve_section

            def solve(cs, w):
                return solve_section(cs, w, method=self.method, n_panels=self.n_panels,
                                     rho=self.rho, g=self.g)
        done, out = {}, []
        for cs in self.contours:                   # per station, O(stations)
            key = contour_key(cs)
            if key not in done:
                done[key] = solve(cs, omega)
            out.append(done[key])
        return out

    def section_data(self, omega):
        """Section coefficients at frequencies omega, moved to G's height.

        Parameters
        ----------
        omega : (n,) array, frequencies [rad/s].

        Returns
        -------
        dict
            "a", "b" (ns, n, 3, 3) added mass and damping per unit length [sway, heave, roll],
            "a_inf" (ns, 3, 3), "psi" (ns, n, 3, p) radiation potentials for unit velocity
            about G's height, the padded panel arrays "yz", "normal", "dl", and the station map
            "distinct" / "expand" of stations sharing a solution.
        """
        omega = np.asarray(omega, dtype=float)
        key = omega.tobytes()
        if key in self._cache:
            return self._cache[key]
        sols = self._solve(omega)
        T = np.eye(3)
        T[0, 2] = self.zg
        ns, nw = len(sols), omega.size
        a = np.empty((ns, nw, 3, 3))
        b = np.empty((ns, nw, 3, 3))
        ainf = np.empty((ns, 3, 3))
        pmax = max(_panel_count(s) for s in sols)
        yz = np.zeros((ns, pmax, 2))
        nrm = np.zeros((ns, pmax, 2))
        dl = np.zeros((ns, pmax))
        psi = np.zeros((ns, nw, 3, pmax), dtype=complex)
        for i, s in enumerate(sols):
            a[i] = T.T @ np.asarray(s.added_mass) @ T
            b[i] = T.T @ np.asarray(s.damping) @ T
            ainf[i] = T.T @ np.asarray(s.a_inf) @ T
            mid, n_out, ln, pot = _panel_fields(s, omega)
            p = ln.size
            yz[i, :p], nrm[i, :p], dl[i, :p] = mid, n_out, ln
            # roll about G's height: psi4_G = psi4_O + zg psi2 (same map as the modes)
            pot = np.einsum("ij,wip->wjp", T, pot)
            psi[i, :, :, :p] = pot
        # stations sharing a solution (see _solve): interpolate once per distinct section
        first = {}
        owner = np.array([first.setdefault(id(s), i) for i, s in enumerate(sols)])
        distinct, expand = np.unique(owner, return_inverse=True)
        out = {"omega": omega, "a": a, "b": b, "a_inf": ainf, "yz": yz, "normal": nrm, "dl": dl,
               "psi": psi, "distinct": distinct, "expand": expand}
        self._cache[key] = out
        return out

    def _interp(self, omega_e, n_grid=None):
        """Section data at arbitrary encounter frequencies: solved exactly at the unique values,
        or (n_grid given) on a geometric grid and interpolated by cubic splines in omega."""
        we = np.asarray(omega_e, dtype=float)
        key = (we.tobytes(), n_grid, self._grid_range)
        if key in self._interp_cache:       # radiation and diffraction ask for the same cells
            return self._interp_cache[key]
        flat = we.reshape(-1)
        good = flat > 0
        if not np.any(good):
            raise InputError("all encounter frequencies are <= 0", field="omega", value=float(flat.max()))
        if n_grid is None:
            u, inv = np.unique(flat[good], return_inverse=True)
            pool = self._exact_pool
            if pool is not None:              # all speeds of a hydrodb() call: one solve
                at = np.minimum(np.searchsorted(pool, u), pool.size - 1)
                if np.array_equal(pool[at], u):
                    u, inv = pool, at[inv]
            d = self.section_data(u)

            def pick(arr, distinct=False):
                return (arr[d["distinct"]] if distinct else arr).take(inv, axis=1)
        else:
            lo, hi = flat[good].min(), flat[good].max()
            if self._grid_range is not None:      # one grid for all speeds of a hydrodb() call
                lo, hi = min(lo, self._grid_range[0]), max(hi, self._grid_range[1])
            grid = np.geomspace(lo, hi, int(n_grid)) if hi > lo else np.array([lo])
            d = self.section_data(grid)
            if grid.size < 4:
                raise InputError("interpolation needs >= 4 grid frequencies", field="n_grid",
                                 value=n_grid)
            lg = np.log(grid)
            q = np.log(flat[good])
            def pick(arr, distinct=False):
                out = CubicSpline(lg, arr[d["distinct"]], axis=1)(q)
                return out if distinct else out.take(d["expand"], axis=0)
        res = {k: d[k] for k in ("a_inf", "yz", "normal", "dl", "distinct", "expand")}
        res["good"] = good
        for k in ("a", "b"):
            res[k] = pick(d[k])
        res["psi_distinct"] = pick(d["psi"], distinct=True)     # (distinct sections, m, 3, p)
        res["omega"] = flat[good]
        self._interp_cache[key] = res
        return res


def _panel_count(s):
    return int(np.asarray(s.lengths).size)


def _panel_fields(s, omega):
    """Panel midpoints (p, 2), normals out of the body (p, 2), lengths (p,) and radiation
    potentials per unit velocity (n, 3, p) of a SectionHydro (mjship.strip.section)."""
    return (np.asarray(s.midpoints, float), np.asarray(s.normals, float),
            np.asarray(s.lengths, float), np.asarray(s.phi, complex))
