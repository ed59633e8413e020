"""A fixed lifting fin on the hull: lift normal to the fin on the flow that it meets.

A thin-wing sketch written from docs/plugins.md: with w the water's velocity relative to the fin
(earth frame, w = -(U e_x + velocity of the fin's point)), n the fin's normal and s its span axis,
the lift is F = 1/2 rho A C_La |w - (w.s) s| (w.n) n, so that in steady flow at small incidence
F = 1/2 rho U^2 A C_La alpha (Whicker & Fehlner 1958 give C_La for low aspect ratios). Earth frame,
wrench about G through ShipState.wrench; the fin is a massless MuJoCo body welded to the hull.
"""
import mujoco
import numpy as np

import mjship


class SimpleFin(mjship.Plugin):
    name = "simple_fin"
    parameters = (
        mjship.Parameter("position", "m", "required", "fin centre, body frame from G"),
        mjship.Parameter("area", "m^2", "required", "planform area A"),
        mjship.Parameter("angle_deg", "deg", "0", "incidence; positive lifts along +z at speed"),
        mjship.Parameter("lift_slope", "1/rad", "3.0", "lift-curve slope C_La"))
    output_units = {"lift": "N"}

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = mjship.Params(self.name, params, scenario, self.parameter_names())
        self.r = p.vector("position", 3)
        if self.r is None:
            raise mjship.InputError("is required", file=p.file, field=p.field("position"))
        self.area = p.number("area", positive=True, required=True)
        self.k = 0.5 * ship.rho * self.area * p.number("lift_slope", 3.0, positive=True)
        d = np.radians(p.number("angle_deg", 0.0))
        self.n, self.s = np.array([-np.sin(d), 0.0, np.cos(d)]), np.array([0.0, 1.0, 0.0])
        self.lift = 0.0

    def edit_spec(self, spec, ctx):
        half = 0.5 * np.sqrt(self.area)
        fin = ctx.hull.add_body(name="fin", pos=self.r.tolist())
        fin.add_geom(name="fin", type=mujoco.mjtGeom.mjGEOM_BOX, size=[half, half, 0.02 * half],
                     contype=0, conaffinity=0, mass=0.0, rgba=[0.2, 0.2, 0.8, 1.0])

    def force(self, t, state, x):
        w = -(np.array([state.U, 0.0, 0.0]) + state.point_velocity(self.r[None])[0])
        n, s = state.R @ self.n, state.R @ self.s
        self.lift = self.k * np.linalg.norm(w - (w @ s) * s) * (w @ n)
        return state.wrench(self.r, self.lift * n)

    def outputs(self):
        return {"lift": self.lift}
