"""Air in compartments and air flow through openings (Vredeveldt & Journee 1993, sec. 4.2-4.3 and
appendix B).

Air states: ``isothermal`` (P V = M R T), ``isentropic`` (P = P0 (rho / rho0)^gamma) and
``atmospheric`` (open to the atmosphere, P = P_atm). Mass flow through an opening of effective
area F A: the isentropic nozzle (Saint-Venant & Wantzel), choked below the critical pressure
ratio, written as m_dot = F A sqrt(2 rho_u) Y(r) dp / (dp^2 + dp_r^2)^(1/4) with the expansion
factor Y and a small regularising pressure dp_r. Pressures in Pa, masses in kg, volumes in m^3.
Equations: docs/theory/flooding.md ("Air").
"""
from __future__ import annotations

import numpy as np

from mjship.conventions import P_ATM

R_AIR = 287.05     # J/(kg K), specific gas constant of dry air
GAMMA = 1.4        # ratio of specific heats c_p / c_v of air
T_AIR = 288.15     # K, air temperature (15 C)
R_CRIT = (2.0 / (GAMMA + 1.0)) ** (GAMMA / (GAMMA - 1.0))   # 0.528: choking pressure ratio
LAWS = ("isothermal", "isentropic", "atmospheric")


def density_atm(p=P_ATM, T=T_AIR):
    """Air density [kg/m^3] at pressure p [Pa] and temperature T [K] (ideal gas)."""
    return p / (R_AIR * T)


def pressure(mass, volume, isentropic, T=T_AIR, p0=P_ATM):
    """Air pressure [Pa] of air masses [kg] in volumes [m^3]; ``isentropic`` a boolean array."""
    rho = mass / volume
    iso = rho * R_AIR * T
    rho0 = p0 / (R_AIR * T)
    adi = p0 * np.abs(rho / rho0) ** GAMMA
    return np.where(isentropic, adi, iso)


def dpressure_dmass(mass, volume, isentropic, T=T_AIR, p0=P_ATM):
    """dP/dM at constant volume (for the step-size dependent regularisation)."""
    p = pressure(mass, volume, isentropic, T, p0)
    return np.where(isentropic, GAMMA, 1.0) * p / np.maximum(mass, 1e-300)


def expansion_factor(r):
    """Y(r) = compressible / incompressible mass flow at the pressure ratio r = p_d / p_u <= 1."""
    r = np.clip(r, R_CRIT, 1.0)
    eps = 1.0 - r
    g = GAMMA
    with np.errstate(invalid="ignore", divide="ignore"):
        y2 = g / (g - 1.0) * (r ** (2.0 / g) - r ** ((g + 1.0) / g)) / eps
    # series near r = 1: Y = 1 - 3 eps / (4 gamma) + O(eps^2)
    return np.where(eps < 1e-4, 1.0 - 0.75 * eps / g, np.sqrt(np.abs(y2)))


def mass_flow(FA, p_up, rho_up, p_dn, dp_reg):
    """Air mass flow [kg/s] from the upstream to the downstream side (>= 0 for p_up >= p_dn)."""
    # choked below r_crit: the flow is that at the critical ratio (dp counted up to there)
    dp = np.minimum(p_up - p_dn, p_up * (1.0 - R_CRIT))
    Y = expansion_factor(p_dn / p_up)
    return FA * np.sqrt(2.0 * rho_up) * Y * dp / (dp * dp + dp_reg * dp_reg) ** 0.25
