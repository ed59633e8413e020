"""Units, frames and sign conventions used everywhere in mjship.

Units
    SI inside (m, kg, s, N, rad). Degrees only at the input/output edges (ship files may give
    angles in degrees where the key name ends in ``_deg``; records store radians and say so).

Hull frame (ship file and meshes)
    x forward, y to port, z up. Origin on the baseline (keel), at the station given by the hull
    generator (midships for the parametric hulls, the mesh origin for imported meshes).

Body frame (MuJoCo body of the hull)
    Parallel to the hull frame, origin at the centre of gravity G. Hydrodynamic coefficients
    (HydroDB) are about G unless the dataset's ``rotation_center`` attribute says otherwise.

Earth frame (MuJoCo world)
    z up, z = 0 the calm free surface, x along the ship's mean course (for a ship with mean speed
    U the seakeeping frame moves with U along +x; the MuJoCo world is that frame).

Generalised coordinates, "6 DOF": surge, sway, heave (position of G in the earth frame) and roll,
pitch, yaw as Euler angles in yaw-pitch-roll (z-y'-x'') order: R = Rz(yaw) Ry(pitch) Rx(roll).
Velocities: MuJoCo's free joint gives linear velocity of G in the earth frame and angular velocity
in the body frame; records store both, plus Euler angle rates.

Forces from plugins are a 6-vector [Fx, Fy, Fz, Mx, My, Mz]: force on the hull in the earth frame
and moment about G in the earth frame. The core maps it to MuJoCo's generalised force.

Complex amplitudes use Capytaine's time sign: x(t) = Re(X exp(-i omega t)).
Wave direction beta: 0 = waves travelling towards +x (following seas for a ship heading +x),
pi/2 = travelling towards +y (waves from starboard), pi = head seas; as Capytaine.
"""
import numpy as np

G = 9.81          # m/s^2, standard gravity used throughout
RHO_SEA = 1025.0  # kg/m^3
RHO_FRESH = 1000.0
NU_SEA = 1.19e-6  # m^2/s kinematic viscosity of sea water at 15 C (ITTC)
P_ATM = 101325.0  # Pa

DOF_NAMES = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")  # Capytaine's names


def rotation_matrix(roll, pitch, yaw):
    """Body-to-earth rotation R = Rz(yaw) @ Ry(pitch) @ Rx(roll).

    Parameters
    ----------
    roll, pitch, yaw : float, Euler angles [rad] (z-y'-x'' order).

    Returns
    -------
    (3, 3) array
    """
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def quat_from_euler(roll, pitch, yaw):
    """MuJoCo quaternion (w, x, y, z) of :func:`rotation_matrix`.

    Parameters
    ----------
    roll, pitch, yaw : float, Euler angles [rad].

    Returns
    -------
    (4,) array
    """
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    return np.array([
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ])
