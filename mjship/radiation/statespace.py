"""State-space form of the radiation memory by vector fitting.

Offers :func:`fit_state_space`, which identifies x' = A x + B nu, mu = C x for the memory term
mu = int K nu of a :class:`~mjship.radiation.retardation.RadiationModel`, and the
:class:`StateSpace` it returns (frequency response, impulse response, exact discretisation).
Each significant entry H_ij(i omega) (sign exp(+i omega t)) is fitted by vector fitting
(Gustavsen & Semlyen 1999) with H(0) = 0 at zero speed (Perez & Fossen 2008) and passive diagonal
entries; see docs/theory/radiation.md.
"""
from __future__ import annotations

import functools
import logging
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.optimize

from mjship.radiation.retardation import RadiationModel

log = logging.getLogger(__name__)


# ---------------------------------------------------------------------------------------------
# state space by vector fitting
def _basis(s, poles):
    """Real-parameter basis for strictly proper rational functions with the given poles
    (complex poles with positive imaginary part stand for conjugate pairs): (m, n_par)."""
    cols = []
    for a in poles:
        if abs(a.imag) > 0:
            cols.append(1 / (s - a) + 1 / (s - np.conj(a)))
            cols.append(1j / (s - a) - 1j / (s - np.conj(a)))
        else:
            cols.append(1 / (s - a.real))
    return np.stack(cols, 1)


def _vf_poles(s, f, poles, n_iter=15):
    """Vector-fitting pole relocation (Gustavsen & Semlyen 1999) for the columns of f (m, q),
    common poles. Returns the relocated stable poles."""
    for _ in range(n_iter):
        Phi = _basis(s, poles)
        m, n = Phi.shape
        q = f.shape[1]
        # unknowns: residues c_k (n each), sigma residues ct (n); sum_k c_k phi - f sigma_res phi = f
        rows, rhs = [], []
        for k in range(q):
            blk = np.zeros((m, n * q + n), complex)
            blk[:, k * n:(k + 1) * n] = Phi
            blk[:, n * q:] = -f[:, k:k + 1] * Phi
            rows.append(blk)
            rhs.append(f[:, k])
        M = np.concatenate(rows)
        y = np.concatenate(rhs)
        Mr = np.concatenate([M.real, M.imag])
        yr = np.concatenate([y.real, y.imag])
        scale = np.linalg.norm(Mr, axis=0)
        scale[scale == 0] = 1
        sol = np.linalg.lstsq(Mr / scale, yr, rcond=None)[0] / scale
        ct = sol[n * q:]
        # zeros of sigma = eig(Lambda - b ct^T) in the real realisation of the basis
        Lam = np.zeros((n, n))
        b = np.zeros(n)
        i = 0
        for a in poles:
            if abs(a.imag) > 0:
                Lam[i:i + 2, i:i + 2] = [[a.real, a.imag], [-a.imag, a.real]]
                b[i:i + 2] = [2.0, 0.0]
                i += 2
            else:
                Lam[i, i] = a.real
                b[i] = 1.0
                i += 1
        z = np.linalg.eigvals(Lam - np.outer(b, ct))
        z = np.where(z.real > 0, -z.real + 1j * z.imag, z)  # reflect unstable poles
        z = z[z.imag >= -1e-12 * np.abs(z)]  # keep one of each pair
        real = z[np.abs(z.imag) <= 1e-9 * np.abs(z)]
        cplx = z[np.abs(z.imag) > 1e-9 * np.abs(z)]
        poles = np.concatenate([cplx, real.real + 0j])
    return poles


def _fit_residues(s, f, poles, zero_dc=False, passive=False, s_check=None):
    """Least-squares residues for fixed poles; zero_dc: H(0) = 0 exactly; passive: Re H >= 0 on
    s_check (a convex QP, solved with SLSQP from the unconstrained solution)."""
    Phi = _basis(s, poles)
    Mr = np.concatenate([Phi.real, Phi.imag])
    yr = np.concatenate([f.real, f.imag])
    scale = np.linalg.norm(Mr, axis=0)
    scale[scale == 0] = 1
    Mr = Mr / scale
    Eq = None
    if zero_dc:
        Eq = (_basis(np.array([0j]), poles).real / scale)
    if Eq is None:
        x = np.linalg.lstsq(Mr, yr, rcond=None)[0]
    else:  # equality-constrained least squares via the KKT system
        n = Mr.shape[1]
        KKT = np.block([[2 * Mr.T @ Mr, Eq.T], [Eq, np.zeros((1, 1))]])
        x = np.linalg.lstsq(KKT, np.concatenate([2 * Mr.T @ yr, [0.0]]), rcond=None)[0][:n]
    if passive and s_check is not None:
        P = _basis(s_check, poles).real / scale
        obj = lambda v: np.sum((Mr @ v - yr) ** 2)  # noqa: E731
        jac = lambda v: 2 * Mr.T @ (Mr @ v - yr)  # noqa: E731
        active = np.zeros(P.shape[0], bool)
        for _ in range(8):  # active set: constrain the violated points (and neighbours) only
            viol = (P @ x) < 0
            if not viol.any():
                break
            active |= viol | np.roll(viol, 1) | np.roll(viol, -1)
            Pa = P[active]
            cons = [{"type": "ineq", "fun": lambda v, Pa=Pa: Pa @ v, "jac": lambda v, Pa=Pa: Pa}]
            if Eq is not None:
                cons.append({"type": "eq", "fun": lambda v: Eq @ v, "jac": lambda v: Eq})
            x = scipy.optimize.minimize(obj, x, jac=jac, constraints=cons, method="SLSQP",
                                        options={"maxiter": 200, "ftol": 1e-14}).x
    return x / scale


def _realise(poles, c):
    """Real state-space (A, b, c) of sum of pole/residue terms with real parameters c."""
    n = c.size
    A = np.zeros((n, n))
    b = np.zeros(n)
    C = np.zeros(n)
    i = 0
    for a in poles:
        if abs(a.imag) > 0:
            # complex state z' = a z + u, y = 2 Re(r z), r = c1 + i c2
            A[i:i + 2, i:i + 2] = [[a.real, -a.imag], [a.imag, a.real]]
            b[i] = 1.0
            C[i:i + 2] = [2 * c[i], -2 * c[i + 1]]
            i += 2
        else:
            A[i, i] = a.real
            b[i] = 1.0
            C[i] = c[i]
            i += 1
    return A, b, C


@dataclass
class StateSpace:
    """Radiation memory as x' = A x + B nu, mu = C x (mu: the memory force int K nu, eq. (4) fitted).

    Attributes
    ----------
    A : (n, n) array; B : (n, 6) array; C : (6, n) array.
    entries : dict, per fitted (i, j) its "order", fit "error", "ok" flag and state "slice".
    tol : float, the stated fit tolerance (relative to max |H_ij|).
    passive : bool, Re H(i omega) positive semi-definite on the check grid (within ``tol``).
    min_eig : float, its most negative eigenvalue relative to the largest.
    omega_fit : (m,) array, fit frequencies [rad/s].
    """
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    entries: dict
    tol: float
    passive: bool
    min_eig: float
    omega_fit: np.ndarray

    @property
    def n(self):
        """Number of states."""
        return self.A.shape[0]

    @functools.cached_property
    def poles(self):
        """Eigenvalues of A [1/s] (computed once)."""
        return np.linalg.eigvals(self.A) if self.n else np.zeros(0)

    def response(self, omega):
        """Fitted frequency response H_fit(i omega), evaluated block by block.

        Parameters
        ----------
        omega : (m,) array, frequencies [rad/s].

        Returns
        -------
        H : (m, 6, 6) complex array.
        """
        omega = np.asarray(omega, float)
        out = np.zeros((omega.size, 6, 6), complex)
        for (i, j), e in self.entries.items():
            sl = e["slice"]
            A, b, c = self.A[sl, sl], self.B[sl, j], self.C[i, sl]
            lam, V = np.linalg.eig(A)
            bt = np.linalg.solve(V, b)
            ct = c @ V
            out[:, i, j] = (ct * bt / (1j * omega[:, None] - lam[None])).sum(1)
        return out

    def impulse(self, t):
        """Impulse response C exp(A t) B (the fitted K(t)).

        Parameters
        ----------
        t : (m,) array, times [s].

        Returns
        -------
        K : (m, 6, 6) array.
        """
        t = np.asarray(t, float)
        out = np.zeros((t.size, 6, 6))
        for (i, j), e in self.entries.items():
            sl = e["slice"]
            A, b, c = self.A[sl, sl], self.B[sl, j], self.C[i, sl]
            lam, V = np.linalg.eig(A)
            bt = np.linalg.solve(V, b)
            ct = c @ V
            out[:, i, j] = (ct * bt * np.exp(lam[None] * t[:, None])).sum(1).real
        return out

    def discretize(self, dt):
        """Exact update for a velocity linear over the step (first-order hold).

        x_{n+1} = Phi x_n + G0 nu_n + G1 (nu_{n+1} - nu_n), from one matrix exponential of
        [[A dt, B dt, 0], [0, 0, I], [0, 0, 0]] (Franklin, Powell & Workman, Digital Control,
        sec. 6.3); stable for any dt.

        Parameters
        ----------
        dt : float, time step [s].

        Returns
        -------
        Phi : (n, n) array; G0 : (n, 6) array; G1 : (n, 6) array.
        """
        cache = self.__dict__.setdefault("_discrete", {})
        if dt not in cache:   # the members of a batch share one fitted model and time step
            n, m = self.n, self.B.shape[1]
            M = np.zeros((n + 2 * m, n + 2 * m))
            M[:n, :n] = self.A * dt
            M[:n, n:n + m] = self.B * dt
            M[n:n + m, n + m:] = np.eye(m)
            E = scipy.linalg.expm(M)
            cache[dt] = (E[:n, :n], E[:n, n:n + m], E[:n, n + m:])
        return tuple(a.copy() for a in cache[dt])

    def max_dt(self, samples_per_period=10):
        """Longest time step that samples the fastest fitted mode adequately.

        Parameters
        ----------
        samples_per_period : int, points per period / decay time of the fastest pole.

        Returns
        -------
        float, time step [s] (inf without states).
        """
        lam = self.poles
        if lam.size == 0:
            return np.inf
        return float(2 * np.pi / (samples_per_period * np.abs(lam).max()))


def fit_state_space(model: RadiationModel, tol=0.005, max_pairs=14, omega_max=None, n_omega=240,
                    enforce_passivity=True):
    """Identify a stable, passive state-space model of the memory term of ``model``.

    Data: H(i omega) of eq. (4) from the truncated K(t) on ``n_omega`` frequencies over
    (0, omega_max]. Per significant entry the number of pole pairs grows from 1 until
    max |H_fit - H| / max |H| <= tol, then the fastest poles not needed are dropped. Entries
    that do not reach ``tol`` keep their best fit, are flagged in ``entries[..]["ok"]`` and
    logged as one warning (logger ``mjship.radiation.statespace``).

    Parameters
    ----------
    model : RadiationModel
    tol : float, relative fit tolerance.
    max_pairs : int, most pole pairs per entry.
    omega_max : float or None, highest fit frequency [rad/s] (default 3 omega_N).
    n_omega : int, number of fit frequencies.
    enforce_passivity : bool, constrain Re H_ii >= 0 on a 4x denser grid up to 4 omega_max.

    Returns
    -------
    StateSpace
    """
    wN = model.omega[-1]
    omega_max = 3.0 * wN if omega_max is None else omega_max
    w = np.linspace(omega_max / n_omega, omega_max, n_omega)
    Hd = model.H(w)
    w_chk = np.linspace(omega_max / (4 * n_omega), 4 * omega_max, 8 * n_omega)
    zero_dc = model.forward_speed == 0.0
    blocks, entries = [], {}
    n0 = 0
    for i, j in zip(*np.nonzero(model.mask)):
        f = Hd[:, i, j]
        scale = np.abs(f).max()
        if scale == 0:
            continue
        passive = enforce_passivity and i == j
        err, poles, c = _fit_entry(w, f, scale, tol, max_pairs, zero_dc, passive, 1j * w_chk)
        A, b, C = _realise(poles, c)
        k = A.shape[0]
        blocks.append((i, j, A, b, C))
        entries[(int(i), int(j))] = {"order": k, "error": float(err), "ok": bool(err <= tol),
                                     "slice": slice(n0, n0 + k)}
        n0 += k
    ss = _assemble(blocks, entries, n0, tol, w)
    if zero_dc:
        _check_passivity(ss, w_chk, tol)
    bad = [k for k, e in entries.items() if not e["ok"]]
    if bad:
        log.warning("radiation state space: entries %s did not reach the fit tolerance %s "
                    "with %d pole pairs", bad, tol, max_pairs)
    return ss


def _fit_entry(w, f, scale, tol, max_pairs, zero_dc, passive, s_check):
    """Fit one entry f(i w): grow the pole pairs until the error is within tol (passivity
    constrained on the candidate only), then drop the fastest poles while it stays within tol
    (they would set the time step). Returns (error, poles, residues)."""
    s = 1j * w
    best = None
    for npair in range(1, max_pairs + 1):
        beta = np.geomspace(w[0] * 2, w[-1] / 1.5, npair)
        poles0 = -beta / 50 + 1j * beta
        poles = _vf_poles(s, f[:, None], poles0, n_iter=8)
        Phi = _basis(s, poles)
        c = _fit_residues(s, f, poles, zero_dc=zero_dc)
        err = np.abs(Phi @ c - f).max() / scale
        if err <= tol and passive:  # constrain only the candidate
            c = _fit_residues(s, f, poles, zero_dc=zero_dc, passive=True, s_check=s_check)
            err = np.abs(Phi @ c - f).max() / scale
        if best is None or err < best[0]:
            best = (err, poles, c)
        if err <= tol:
            break
    err, poles, c = best
    if err <= tol:  # drop fast modes the fit does not need
        while poles.size > 1:
            trial = np.delete(poles, np.argmax(np.abs(poles)))
            ct = _fit_residues(s, f, trial, zero_dc=zero_dc, passive=passive, s_check=s_check)
            et = np.abs(_basis(s, trial) @ ct - f).max() / scale
            if et > tol:
                break
            poles, c, err = trial, ct, et
    return err, poles, c


def _assemble(blocks, entries, n0, tol, w):
    """Block-diagonal StateSpace of the per-entry realisations."""
    Atot = np.zeros((n0, n0))
    Btot = np.zeros((n0, 6))
    Ctot = np.zeros((6, n0))
    for (i, j, A, b, C), e in zip(blocks, entries.values()):
        sl = e["slice"]
        Atot[sl, sl] = A
        Btot[sl, j] = b
        Ctot[i, sl] = C
    return StateSpace(Atot, Btot, Ctot, entries, tol, True, 0.0, w)


def _check_passivity(ss, w_chk, tol):
    """Set ss.min_eig / ss.passive from the eigenvalues of Re H_fit on w_chk; warn if not passive
    (violations below the fit error are noise)."""
    Hf = ss.response(w_chk)
    ev = np.linalg.eigvalsh(0.5 * (Hf.real + np.swapaxes(Hf.real, 1, 2)))
    top = np.abs(ev).max() if ev.size else 1.0
    ss.min_eig = float(ev.min() / top) if top > 0 else 0.0
    ss.passive = bool(ss.min_eig >= -tol)
    if not ss.passive:
        log.warning("radiation state space: Re H(i omega) has a negative eigenvalue %.2g "
                    "(relative); the coupled model is not strictly passive", ss.min_eig)
