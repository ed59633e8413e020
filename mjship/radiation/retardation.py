"""Retardation functions K(t) from B(omega) and Ogilvie's relations, for the Cummins equation.

Offers :func:`retardation` (K(t), eq. (1)), the inverse relations (:func:`added_mass_from_K`,
:func:`damping_from_K`, :func:`memory_response`), the A_inf / C_U identification
(:func:`fit_infinite_terms`) and :func:`radiation_model`, which builds a :class:`RadiationModel`
from a HydroDB. Matrices are [influenced_dof i, radiating_dof j], about the database's rotation
centre (G); frequency responses use the engineering sign exp(+i omega t). Equations: Cummins
(1962) and Ogilvie (1964), numbered as in docs/theory/radiation.md.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.interpolate

from mjship.conventions import DOF_NAMES
from mjship.errors import InputError

_TAIL_P = (2.0, 7.0)
_TAIL_SPAN = 40.0
REFINE = 8  # PCHIP sub-intervals per database interval


# ---------------------------------------------------------------------------------------------
# exact integrals of piecewise-linear data against exp(i s x)
def _filon(x, y, s):
    """int_{x0}^{xN} y(x) exp(i s x) dx for y piecewise linear on nodes x (n,), values y (n, ...),
    at each s (m,). Returns (m, ...) complex. Exact for the interpolant (no aliasing)."""
    x = np.asarray(x, float)
    s = np.asarray(s, float)
    h = np.diff(x)                                   # (n-1,)
    th = s[:, None] * h[None, :]                     # (m, n-1)
    small = np.abs(th) < 1e-2
    ths = np.where(small, 1.0, th)
    e = np.exp(1j * th)
    g0 = np.where(small, 1 + 0.5j * th - th ** 2 / 6 - 1j * th ** 3 / 24,
                  (e - 1) / (1j * ths))
    g1 = np.where(small, 0.5 + 1j * th / 3 - th ** 2 / 8 - 1j * th ** 3 / 30,
                  e / (1j * ths) + (e - 1) / ths ** 2)
    base = np.exp(1j * s[:, None] * x[None, :-1]) * h[None, :]
    w = np.zeros((s.size, x.size), complex)
    w[:, :-1] += base * (g0 - g1)
    w[:, 1:] += base * g1
    return np.tensordot(w, np.asarray(y), axes=(1, 0))


# ---------------------------------------------------------------------------------------------
def tail_exponent(omega, B):
    """Decay exponent p of B(omega) ~ omega^-p from the last quarter of the data.

    Parameters
    ----------
    omega : (n,) array, ascending frequencies [rad/s].
    B : (n, ...) array, damping (or B - B_inf).

    Returns
    -------
    p : (...) array, per entry, clamped to [2, 7].
    """
    omega = np.asarray(omega, float)
    B = np.asarray(B, float)
    k = max(3, omega.size // 4)
    lw = np.log(omega[-k:])
    lb = np.log(np.maximum(np.abs(B[-k:]), 1e-300))
    lw_c = lw - lw.mean()
    slope = np.tensordot(lw_c, lb - lb.mean(axis=0), axes=(0, 0)) / (lw_c @ lw_c)
    return np.clip(-slope, *_TAIL_P)


def extend_damping(omega, B, B_inf=None, p=None, zero_speed=True, refine=None):
    """B - B_inf on an extended grid: a node at omega = 0, the data (PCHIP-refined), a power-law tail.

    Parameters
    ----------
    omega : (n,) array, ascending frequencies [rad/s].
    B : (n, ...) array, damping.
    B_inf : (...) array or None, high-frequency limit of B (zero when None).
    p : (...) array or None, tail exponents (default :func:`tail_exponent`).
    zero_speed : bool, True: B - B_inf -> 0 at omega = 0; False: flat below the first frequency.
    refine : int or None, PCHIP sub-intervals per data interval (default ``REFINE``).

    Returns
    -------
    omega_ext : (n',) array [rad/s].
    dB_ext : (n', ...) array, B - B_inf on ``omega_ext``.
    """
    omega = np.asarray(omega, float)
    B = np.asarray(B, float)
    dB = B - (0.0 if B_inf is None else np.asarray(B_inf, float))
    if p is None:
        p = tail_exponent(omega, dB)
    refine = REFINE if refine is None else refine
    if refine > 1:  # shape-preserving cubic (PCHIP) between the data, then exact linear pieces
        wr = np.concatenate([np.linspace(a, b, refine, endpoint=False)
                             for a, b in zip(omega[:-1], omega[1:])] + [omega[-1:]])
        dB = scipy.interpolate.PchipInterpolator(omega, dB, axis=0)(wr)
        omega = wr
    wN = omega[-1]
    wt = wN * np.geomspace(1.0, _TAIL_SPAN, 60)[1:]
    tail = dB[-1][None] * (wN / wt).reshape((-1,) + (1,) * (B.ndim - 1)) ** np.asarray(p)[None]
    head = np.zeros_like(dB[:1]) if zero_speed else dB[:1]
    w = np.concatenate([[0.0], omega, wt]) if omega[0] > 0 else np.concatenate([omega, wt])
    parts = [head, dB, tail] if omega[0] > 0 else [dB, tail]
    return w, np.concatenate(parts, axis=0)


def retardation(omega, B, t, B_inf=None, p=None, zero_speed=True):
    """Retardation functions K(t) = (2/pi) int_0^inf (B - B_inf) cos(omega t) domega, eq. (1).

    Parameters
    ----------
    omega : (n,) array, ascending frequencies [rad/s].
    B : (n, ...) array, damping.
    t : (m,) array, times [s].
    B_inf, p, zero_speed : as :func:`extend_damping`.

    Returns
    -------
    K : (m, ...) array, B's units per second (N s/m / s for translations).
    """
    w, dB = extend_damping(omega, B, B_inf, p, zero_speed)
    return (2.0 / np.pi) * _filon(w, dB, np.asarray(t, float)).real


def memory_response(t, K, omega):
    """Frequency response H(i omega) = int_0^tmax K(t) exp(-i omega t) dt of the memory, eq. (4).

    Parameters
    ----------
    t : (n,) array, times [s] (K is taken piecewise linear in t).
    K : (n, ...) array, retardation functions.
    omega : (m,) array, frequencies [rad/s].

    Returns
    -------
    H : (m, ...) complex array.
    """
    return np.conj(_filon(t, K, np.asarray(omega, float)))


def added_mass_from_K(t, K, omega, A_inf, C_U=None):
    """Added mass A(omega) = A_inf - C_U/omega^2 - (1/omega) int K(t) sin(omega t) dt, eq. (2).

    Parameters
    ----------
    t : (n,) array, times [s].
    K : (n, ...) array, retardation functions.
    omega : (m,) array, frequencies [rad/s].
    A_inf : (...) array, infinite-frequency added mass.
    C_U : (...) array or None, speed-dependent stiffness.

    Returns
    -------
    A : (m, ...) array.
    """
    omega = np.asarray(omega, float)
    Ks = _filon(t, K, omega).imag
    shape = (-1,) + (1,) * (Ks.ndim - 1)
    A = np.asarray(A_inf)[None] - Ks / omega.reshape(shape)
    if C_U is not None:
        A = A - np.asarray(C_U)[None] / omega.reshape(shape) ** 2
    return A


def damping_from_K(t, K, omega, B_inf=None):
    """Damping B(omega) = B_inf + int K(t) cos(omega t) dt, eq. (3).

    Parameters
    ----------
    t : (n,) array, times [s].
    K : (n, ...) array, retardation functions.
    omega : (m,) array, frequencies [rad/s].
    B_inf : (...) array or None, high-frequency limit of the damping.

    Returns
    -------
    B : (m, ...) array.
    """
    B = _filon(t, K, np.asarray(omega, float)).real
    return B if B_inf is None else B + np.asarray(B_inf)[None]


def fit_infinite_terms(omega, A, t, K, with_stiffness=False):
    """A_inf (and C_U) by least squares of eq. (2) over the database frequencies (Ogilvie 1964).

    Fits A(omega) + (1/omega) int K sin(omega t) dt = A_inf - C_U / omega^2 (at zero speed the
    mean over frequencies).

    Parameters
    ----------
    omega : (n,) array, frequencies [rad/s].
    A : (n, ...) array, added mass.
    t, K : retardation functions K (m, ...) on times t (m,) [s].
    with_stiffness : bool, also fit the speed-dependent stiffness C_U.

    Returns
    -------
    A_inf : (...) array.
    C_U : (...) array or None.
    residual : (n, ...) array.
    """
    omega = np.asarray(omega, float)
    y = np.asarray(A) + (_filon(t, K, omega).imag / omega.reshape((-1,) + (1,) * (A.ndim - 1)))
    cols = [np.ones_like(omega)] + ([-1.0 / omega ** 2] if with_stiffness else [])
    X = np.stack(cols, 1)
    coef, *_ = np.linalg.lstsq(X, y.reshape(omega.size, -1), rcond=None)
    coef = coef.reshape((len(cols),) + A.shape[1:])
    res = y - np.tensordot(X, coef, axes=(1, 0))
    return coef[0], (coef[1] if with_stiffness else None), res


# ---------------------------------------------------------------------------------------------
@dataclass
class RadiationModel:
    """Radiation memory of a HydroDB, as built by :func:`radiation_model`.

    Arrays are (.., 6, 6) indexed [influenced_dof i, radiating_dof j] (force i from motion j),
    about the database's rotation centre (G for mjship's databases).

    Attributes
    ----------
    omega : (n,) database (encounter) frequencies [rad/s]; A, B : (n, 6, 6) added mass, damping.
    A_inf, B_inf, C_U : (6, 6) infinite-frequency added mass, damping limit, speed stiffness.
    t : (m,) time grid [s]; K : (m, 6, 6) truncated retardation functions.
    mask : (6, 6) bool, significant entries; forward_speed : U [m/s].
    A_inf_source : str; tail_p : (6, 6) tail exponents; notes : list of str.
    """
    omega: np.ndarray
    A: np.ndarray
    B: np.ndarray
    A_inf: np.ndarray
    B_inf: np.ndarray
    C_U: np.ndarray
    t: np.ndarray
    K: np.ndarray
    mask: np.ndarray
    forward_speed: float = 0.0
    A_inf_source: str = "database"
    tail_p: np.ndarray | None = None
    notes: list = field(default_factory=list)

    @property
    def t_max(self):
        """Truncation time of K [s]."""
        return float(self.t[-1])

    def K_at(self, t):
        """K at arbitrary times (exact transform, not interpolated).

        Parameters
        ----------
        t : (m,) array, times [s].

        Returns
        -------
        K : (m, 6, 6) array.
        """
        return retardation(self.omega, self.B, t, self.B_inf, self.tail_p,
                           self.forward_speed == 0.0) * self.mask

    def H(self, omega):
        """Memory frequency response, eq. (4), of the truncated K.

        Parameters
        ----------
        omega : (m,) array, frequencies [rad/s].

        Returns
        -------
        H : (m, 6, 6) complex array.
        """
        return memory_response(self.t, self.K, omega)

    def rebuilt_added_mass(self, omega=None):
        """A(omega) rebuilt from the truncated K by eq. (2).

        Parameters
        ----------
        omega : (m,) array or None, frequencies [rad/s] (default the database's).

        Returns
        -------
        A : (m, 6, 6) array.
        """
        om = self.omega if omega is None else np.asarray(omega, float)
        return added_mass_from_K(self.t, self.K, om, self.A_inf,
                                 self.C_U if np.any(self.C_U) else None)

    def rebuilt_damping(self, omega=None):
        """B(omega) rebuilt from the truncated K by eq. (3).

        Parameters
        ----------
        omega : (m,) array or None, frequencies [rad/s] (default the database's).

        Returns
        -------
        B : (m, 6, 6) array.
        """
        om = self.omega if omega is None else np.asarray(omega, float)
        return damping_from_K(self.t, self.K, om, self.B_inf)

    def consistency(self):
        """Deviation of the rebuilt A and B from the database, per significant entry.

        Returns
        -------
        dict
            (dof_i, dof_j) -> (max |A_rebuilt - A| / max |A|, the same for B), over the
            database frequencies.
        """
        Ar, Br = self.rebuilt_added_mass(), self.rebuilt_damping()
        out = {}
        for i, j in zip(*np.nonzero(self.mask)):
            sa = np.abs(self.A[:, i, j]).max()
            sb = np.abs(self.B[:, i, j]).max()
            out[(DOF_NAMES[i], DOF_NAMES[j])] = (
                float(np.abs(Ar[:, i, j] - self.A[:, i, j]).max() / sa) if sa > 0 else 0.0,
                float(np.abs(Br[:, i, j] - self.B[:, i, j]).max() / sb) if sb > 0 else 0.0)
        return out


def _db_arrays(ds, speed=None, heading=None):
    """omega, A, B, A_inf (or None), U from a HydroDB (``mjship.hydrodb.load_hydrodb`` layout;
    a raw Capytaine dataset works too: omega = inf is split off as A_inf). With forward speed the
    radiation coefficients of one heading are used against their encounter frequency
    (``encounter_omega``), the frequency of the ship's oscillation."""
    for var in ("added_mass", "radiation_damping"):
        if var not in ds:
            raise InputError("HydroDB lacks the variable (needed for radiation)", field=var)
    dofs = list(DOF_NAMES)
    if "forward_speed" in ds.dims:
        have = np.asarray(ds["forward_speed"].values, float)
        if speed is None:
            raise InputError(f"HydroDB holds several speeds {have.tolist()} m/s: name one",
                             field="speed")
        k = int(np.argmin(np.abs(have - speed)))
        if not np.isclose(have[k], speed, atol=1e-9):
            raise InputError(f"no data for this speed (has {have.tolist()} m/s)", field="speed",
                             value=speed)
        ds = ds.isel(forward_speed=k)
    U = float(np.atleast_1d(ds["forward_speed"].values).ravel()[0]) if "forward_speed" in ds.coords \
        else 0.0
    if speed is not None and not np.isclose(U, speed, atol=1e-9):
        raise InputError(f"HydroDB is for {U} m/s", field="speed", value=speed)
    A = ds["added_mass"]
    B = ds["radiation_damping"]
    omega = np.asarray(ds["omega"].values, float)
    if "wave_direction" in A.dims:
        betas = np.asarray(ds["wave_direction"].values, float)
        b0 = np.pi if heading is None else float(heading)
        kb = int(np.argmin(np.abs(np.mod(betas - b0 + np.pi, 2 * np.pi) - np.pi)))
        A, B = A.isel(wave_direction=kb), B.isel(wave_direction=kb)
        if "encounter_omega" in ds.coords and "wave_direction" in ds["encounter_omega"].dims:
            omega = np.asarray(ds["encounter_omega"].isel(wave_direction=kb).values, float)
    try:
        A = A.transpose("omega", "influenced_dof", "radiating_dof").sel(
            influenced_dof=dofs, radiating_dof=dofs)
        B = B.transpose("omega", "influenced_dof", "radiating_dof").sel(
            influenced_dof=dofs, radiating_dof=dofs)
    except KeyError:
        raise InputError(f"HydroDB must have the 6 rigid-body DOFs {dofs}", field="radiating_dof",
                         value=list(map(str, ds["radiating_dof"].values))) from None
    A, B = np.asarray(A.values, float), np.asarray(B.values, float)
    A_inf = None
    if "added_mass_inf" in ds:
        ai = ds["added_mass_inf"]
        if "wave_direction" in ai.dims:
            ai = ai.isel(wave_direction=0)
        A_inf = np.asarray(ai.transpose("influenced_dof", "radiating_dof")
                           .sel(influenced_dof=dofs, radiating_dof=dofs).values, float)
    if np.any(np.isinf(omega)):
        A_inf = A[np.isinf(omega)][0]
    fin = np.isfinite(omega) & (omega > 0)
    order = np.argsort(omega[fin])
    return omega[fin][order], A[fin][order], B[fin][order], A_inf, U


def check_frequencies(omega, B, mask, p, min_points=12, edge_fraction=0.05, tail_fraction=0.25,
                      field_name="omega"):
    """Refuse a database that does not resolve the damping well enough for K(t).

    The part of int_0^inf B domega (= pi K(0) / 2) of every diagonal entry that is assumed
    rather than given must be small: below the lowest frequency (B linear to zero there) and
    above the highest (the power-law tail, B_N omega_N / (p - 1)).

    Parameters
    ----------
    omega : (n,) array, ascending frequencies [rad/s].
    B : (n, 6, 6) array, damping minus its high-frequency limit.
    mask : (6, 6) bool array, significant entries.
    p : (6, 6) array, tail exponents (:func:`tail_exponent`).
    min_points : int, fewest frequencies accepted.
    edge_fraction, tail_fraction : float, largest admissible share below / above the data.
    field_name : str, field named in the error.

    Raises
    ------
    InputError
        When any of these limits is exceeded.
    """
    problems = []   # (message, value) in the order of the checks
    if omega.size < min_points:
        problems.append((f"HydroDB has {omega.size} frequencies; K(t) needs at least {min_points}",
                         omega.size))
    lo, hi = float(omega[0]), float(omega[-1])
    for i in range(6):
        if not mask[i, i]:
            continue
        b = np.abs(B[:, i, i])
        head = 0.5 * b[0] * omega[0]
        body = np.trapezoid(b, omega)
        tail = b[-1] * omega[-1] / (p[i, i] - 1)
        total = head + body + tail
        if total <= 0:
            continue
        if head > edge_fraction * total:
            problems.append((
                f"{DOF_NAMES[i]} damping below the lowest frequency {omega[0]:.3g} rad/s would "
                f"carry {head / total:.0%} of its integral (limit {edge_fraction:.0%}): the "
                "database must start at lower frequencies for K(t)", float(omega[0])))
            # the head share grows at least like omega_0 (B linear to zero below it)
            lo = min(lo, 0.5 * omega[0] * edge_fraction * total / head)
        if tail > tail_fraction * total:
            problems.append((
                f"{DOF_NAMES[i]} damping above the highest frequency {omega[-1]:.3g} rad/s would "
                f"carry {tail / total:.0%} of its integral (limit {tail_fraction:.0%}): "
                "the database must reach higher frequencies for K(t)", float(omega[-1])))
            # the tail B_N omega_N / (p - 1) falls like omega_N^(1 - p); margin 1.5 (p is
            # estimated on data that may not have reached the asymptote yet)
            grow = (tail / (tail_fraction * total)) ** (1.0 / max(p[i, i] - 1.0, 1.0))
            hi = max(hi, 1.5 * omega[-1] * grow)
    if not problems:
        return
    msg, value = problems[0]
    raise InputError(f"{msg}; {suggest_frequencies(omega, lo, hi, min_points)}",
                     field=field_name, value=value)


def suggest_frequencies(omega, lo, hi, min_points=12):
    """The fix of a refused database: a ``mjship coefficients`` line with a frequency range.

    Parameters
    ----------
    omega : (n,) array, the database's frequencies [rad/s].
    lo, hi : float, lowest and highest frequency wanted [rad/s].
    min_points : int, fewest frequencies accepted.

    Returns
    -------
    str
        The advice, with ``--omega MIN MAX N``: the database's resolution kept up to 200
        frequencies, at least 100 (as the default scenario's database).
    """
    lo, hi = float(f"{lo:.2g}"), float(f"{hi:.2g}")
    if omega.size > 1:
        dw = min(float(np.min(np.diff(omega))), (hi - lo) / 99)
    else:
        dw = (hi - lo) / 99
    n = max(min_points, 100, min(200, int(np.ceil((hi - lo) / dw - 1e-9)) + 1))
    return (f"regenerate it, e.g. with mjship coefficients SHIP.toml --out FILE.nc "
            f"--omega {lo:g} {hi:g} {n} (or Capytaine over {lo:g} to {hi:g} rad/s, "
            f"{n} frequencies); mjship coefficients' default range is one the time domain "
            "accepts")


def _significant(B, A, rel=1e-3):
    """Entries whose damping (or added mass) exceeds rel of the geometric mean of the two
    diagonal scales; the rest are numerical noise of a symmetric body and are set to zero."""
    sb = np.abs(B).max(axis=0)
    sa = np.abs(A).max(axis=0)
    db, da = np.sqrt(np.diag(sb)), np.sqrt(np.diag(sa))
    return (sb > rel * np.outer(db, db)) | (sa > rel * np.outer(da, da))


def radiation_model(ds, t_max=None, dt_k=None, k_tol=1e-3, edge_fraction=0.05, tail_fraction=0.25,
                    dofs_active=None, speed=None, heading=None, a_inf="database"):
    """Build a :class:`RadiationModel` from a HydroDB (xarray Dataset, Capytaine names).

    Parameters
    ----------
    ds : xarray.Dataset, HydroDB (``mjship.hydrodb.load_hydrodb`` layout or raw Capytaine).
    t_max : float or None, truncation of K [s] (default: where the envelope of every entry
        falls below ``k_tol`` of its peak).
    dt_k : float or None, K's time step [s] (default pi / (12 omega_N)).
    k_tol : float, relative envelope level for the automatic ``t_max``.
    edge_fraction, tail_fraction : float, limits of :func:`check_frequencies`.
    dofs_active : sequence of int or None, DOF indices kept (default all six).
    speed : float or None, forward speed [m/s] to select from a multi-speed database.
    heading : float or None, wave direction [rad] whose radiation data are used at speed
        (default pi, head seas).
    a_inf : {"database", "fit"}, the database's infinite-frequency added mass where it has
        one, or always Ogilvie's least-squares value (better for coarse-mesh data).

    Returns
    -------
    RadiationModel

    Raises
    ------
    InputError
        When the database cannot give K(t) (too few frequencies, damping not decayed at
        either end) or the selection is not in it.
    """
    if a_inf not in ("database", "fit"):
        raise InputError("must be 'database' or 'fit'", field="a_inf", value=a_inf)
    omega, A, B, A_inf, U = _db_arrays(ds, speed, heading)
    if a_inf == "fit":
        A_inf = None
    mask = _significant(B, A)
    if dofs_active is not None:
        act = np.isin(np.arange(6), dofs_active)
        mask &= np.outer(act, act)
    zero_speed = U == 0.0
    B_inf = np.zeros((6, 6))
    if not zero_speed:
        B_inf = B[-1] * mask  # speed terms like U A33_inf: the damping's high-frequency limit
    B = B * mask
    A = A * mask
    p = tail_exponent(omega, B - B_inf)
    check_frequencies(omega, B - B_inf, mask, p, edge_fraction=edge_fraction,
                      tail_fraction=tail_fraction)
    wN = omega[-1]
    dt_k = np.pi / (12 * wN) if dt_k is None else float(dt_k)
    notes = []
    if t_max is None:
        t_max = _automatic_t_max(omega, B, B_inf, p, mask, zero_speed, dt_k, k_tol)
        notes.append(f"t_max = {t_max:.3g} s: K envelope below {k_tol:.0%} of its peak")
    t = np.arange(0.0, t_max + 0.5 * dt_k, dt_k)
    K = retardation(omega, B, t, B_inf, p, zero_speed) * mask
    A_inf, C_U, src = _infinite_terms(omega, A, A_inf, t, K, mask, zero_speed)
    A_inf = A_inf * mask
    return RadiationModel(omega=omega, A=A, B=B, A_inf=A_inf, B_inf=B_inf, C_U=C_U, t=t, K=K,
                          mask=mask, forward_speed=U, A_inf_source=src, tail_p=p, notes=notes)


def _automatic_t_max(omega, B, B_inf, p, mask, zero_speed, dt_k, k_tol):
    """Truncation time where the envelope of |K| (running maximum from t to the probe end) of
    every significant entry has fallen below k_tol of its peak; at least 4 pi / omega_N. The
    probe spans 60 periods of the lowest damping-weighted mean frequency."""
    wN = omega[-1]
    w_mean = []
    for i in range(6):
        if mask[i, i] and np.abs(B[:, i, i] - B_inf[i, i]).max() > 0:
            b = np.abs(B[:, i, i] - B_inf[i, i])
            w_mean.append(np.sum(omega * b) / np.sum(b))
    w_lo = min(w_mean) if w_mean else omega[0]
    probe = 60.0 * 2 * np.pi / w_lo
    tp = np.arange(0.0, probe + dt_k, dt_k)
    Kp = retardation(omega, B, tp, B_inf, p, zero_speed) * mask
    env = np.maximum.accumulate(np.abs(Kp)[::-1], axis=0)[::-1]
    peak = np.abs(Kp).max(axis=0)
    ok = env <= k_tol * np.where(peak > 0, peak, np.inf)
    idx = [np.argmax(ok[:, i, j]) if ok[:, i, j].any() else tp.size - 1
           for i, j in zip(*np.nonzero(mask))]
    t_max = tp[max(idx)] if idx else tp[-1]
    return max(t_max, 4 * np.pi / wN)


def _infinite_terms(omega, A, A_inf, t, K, mask, zero_speed):
    """(A_inf, C_U, source): the database's A_inf, or Ogilvie's least-squares fit when it is
    None; at speed C_U is always fitted (eq. (2))."""
    if A_inf is None:
        A_inf, C_U, _ = fit_infinite_terms(omega, A, t, K, with_stiffness=not zero_speed)
        src = "Ogilvie least squares over the database frequencies"
        C_U = np.zeros((6, 6)) if C_U is None else C_U * mask
    else:
        src = "database"
        C_U = np.zeros((6, 6))
        if not zero_speed:
            _, C_U, _ = fit_infinite_terms(omega, A - A_inf, t, K, with_stiffness=True)
            C_U = C_U * mask
    return A_inf, C_U, src
