"""Hydrostatics against closed forms, an independent 2-D slicing and Capytaine."""
import numpy as np
import pytest

from mjship import hydrostatics as hs
from mjship.errors import InputError
from mjship.geometry import hulls
from mjship.validate.checks_hydrostatics import box_gz_slicing   # independent 2-D reference

RHO, G = 1025.0, 9.81


def test_box_upright_exact():
    L, B, D, T, KG = 60.0, 12.0, 8.0, 3.0, 5.0
    r = hs.hydrostatics(hulls.box(L, B, D, n_x=5, n_y=2, n_z=3), T, kg=KG)
    V = L * B * T
    exact = dict(volume=V, kb=T / 2, bm_t=B ** 2 / (12 * T), bm_l=L ** 2 / (12 * T),
                 waterplane_area=L * B, gm_t=T / 2 + B ** 2 / (12 * T) - KG,
                 gm_l=T / 2 + L ** 2 / (12 * T) - KG, displacement=RHO * V)
    for k, v in exact.items():
        assert getattr(r, k) == pytest.approx(v, rel=1e-9), k
    np.testing.assert_allclose(r.cob, [0, 0, T / 2], atol=1e-12)
    np.testing.assert_allclose(r.cof, [0, 0, T], atol=1e-12)


@pytest.mark.parametrize("B,D,T", [(20.0, 6.0, 4.0), (10.0, 9.0, 2.0)])
def test_box_gz_wall_sided_then_slicing(B, D, T):
    L, KG = 50.0, 4.5
    mesh = hulls.box(L, B, D, n_x=3, n_y=2, n_z=2)
    heels = np.radians(np.arange(0.0, 90.1, 2.5))
    c = hs.gz_curve(mesh, RHO * L * B * T, [0.0, 0.0, KG], heels)
    BM, GM = B ** 2 / (12 * T), T / 2 + B ** 2 / (12 * T) - KG
    limit = min(np.arctan((D - T) / (B / 2)), np.arctan(T / (B / 2)))  # deck edge / bilge
    wall = heels <= limit
    assert wall.sum() >= 3
    ws = np.sin(heels) * (GM + BM / 2 * np.tan(heels) ** 2)
    np.testing.assert_allclose(c.gz[wall], ws[wall], atol=1e-6)
    ref = np.array([box_gz_slicing(B, D, T, KG, p) for p in heels])
    np.testing.assert_allclose(c.gz, ref, atol=1e-9)
    np.testing.assert_allclose(c.trim, 0.0, atol=1e-12)
    np.testing.assert_allclose(c.kn, c.gz + KG * np.sin(heels), atol=1e-12)


def test_box_gz_at_90_deg_closed_form():
    """At 90 deg the box lies on its starboard side: the immersed strip spans the whole depth,
    so z_B = D/2, and the earth horizontal is the hull's -z axis: GZ = z_B - KG = D/2 - KG."""
    L, B, D, T, KG = 50.0, 10.0, 9.0, 2.0, 4.5
    c = hs.gz_curve(hulls.box(L, B, D), RHO * L * B * T, [0, 0, KG], [np.pi / 2])
    assert c.gz[0] == pytest.approx(D / 2 - KG, abs=1e-9)


def test_wigley_volume_converges_to_four_ninths():
    L, B, T, D = 100.0, 10.0, 6.25, 10.0
    exact = 4 / 9 * L * B * T
    errs = []
    for n in (8, 16, 32):
        w = hulls.wigley(L, B, T, D, n_x=2 * n + 1, n_z=n, n_above=1)
        errs.append(abs(hs.hydrostatics(w, T).volume / exact - 1))
    assert errs[-1] < 1e-3
    assert errs[0] / errs[1] > 3.5 and errs[1] / errs[2] > 3.5      # second order
    w = hulls.wigley(L, B, T, D, n_x=2 * 32 + 1, n_z=32, n_above=1)
    r = hs.hydrostatics(w, T)
    assert r.waterplane_area == pytest.approx(2 / 3 * L * B, rel=1e-3)


def test_wigley_kb_closed_form():
    """KB of the Wigley hull: the section area at height zeta is proportional to
    (1 - (zeta/T)^2) at every station, so z_B = T + int zeta w / int w = T - 3T/8."""
    L, B, T, D = 100.0, 10.0, 6.25, 10.0
    zeta = np.linspace(-T, 0, 200001)
    w = 1 - (zeta / T) ** 2
    zb = T + np.trapezoid(zeta * w, zeta) / np.trapezoid(w, zeta)      # = T - 3T/8
    assert zb == pytest.approx(T - 3 * T / 8, rel=1e-9)
    m = hulls.wigley(L, B, T, D, n_x=65, n_z=32, n_above=1)
    assert hs.hydrostatics(m, T).kb == pytest.approx(zb, rel=2e-3)


def test_equilibrium_draft_for_displacement():
    L, B, T, D = 100.0, 10.0, 6.25, 10.0
    m = hulls.wigley(L, B, T, D, n_x=161, n_z=40, n_above=1)
    # displacement of the mesh at T: found back to round-off (the solver's own accuracy)
    mass = hs.hydrostatics(m, T).displacement
    assert hs.equilibrium(m, mass, None).draft == pytest.approx(T, abs=1e-9)
    # the analytic Wigley displacement (Cb = 4/9): within 1 mm on this mesh (the 0.8 mm left is
    # the mesh's volume deficit, O(h^2), divided by the waterplane area)
    eq = hs.equilibrium(m, RHO * 4 / 9 * L * B * T, None)
    assert abs(eq.draft - T) < 1e-3
    # off-centre LCG: the hull trims until B is under G, displacement kept
    cog = np.array([3.0, 0.0, 4.0])
    eq = hs.equilibrium(m, mass, cog)
    assert eq.trim > 0                                      # bow down for G forward
    r = hs.hydrostatics(m, eq.draft, trim=eq.trim)
    assert r.displacement == pytest.approx(mass, rel=1e-10)
    # B and G on one vertical: their earth x coincide
    from mjship.conventions import rotation_matrix
    R = rotation_matrix(0, eq.trim, 0)
    assert (R @ (r.cob - cog))[0] == pytest.approx(0.0, abs=1e-9)


def test_box_stiffness_closed_form():
    L, B, D, T, KG = 60.0, 12.0, 8.0, 3.0, 5.0
    m = hulls.box(L, B, D)
    mass = RHO * L * B * T
    C = hs.stiffness_matrix(m, mass=mass, cog=[0, 0, KG], draft=T)
    V = L * B * T
    assert C[2, 2] == pytest.approx(RHO * G * L * B, rel=1e-12)
    assert C[3, 3] == pytest.approx(RHO * G * V * (T / 2 + B ** 2 / (12 * T) - KG), rel=1e-12)
    assert C[4, 4] == pytest.approx(RHO * G * V * (T / 2 + L ** 2 / (12 * T) - KG), rel=1e-12)
    off = C.copy()
    off[[2, 3, 4], [2, 3, 4]] = 0
    assert np.abs(off).max() < 1e-6 * C[2, 2]


def test_stiffness_against_capytaine():
    """Capytaine 3.0's hydrostatic stiffness of its own box mesh uses a second-order (midpoint)
    waterplane quadrature; Richardson-extrapolating two of its resolutions must meet our exact
    values. Its off-centre-LCG terms (C35, C46) use its exact panel integrals."""
    cpt = pytest.importorskip("capytaine")
    L, B, D, T = 20.0, 6.0, 4.0, 1.5
    cog = np.array([0.7, 0.0, 0.5 + T])                     # hull frame
    ours = hs.stiffness_matrix(hulls.box(L, B, D), mass=RHO * L * B * T, cog=cog, draft=T,
                               rho=RHO, g=G)
    res = []
    for n in (1, 2):
        mesh = cpt.mesh_parallelepiped(size=(L, B, D), center=(0, 0, D / 2 - T),
                                       resolution=(10 * n, 6 * n, 4 * n))
        c_e = cog - [0, 0, T]
        body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=c_e),
                                center_of_mass=c_e, mass=RHO * L * B * T)
        res.append(body.compute_hydrostatic_stiffness(rho=RHO, g=G).values)
    extrap = (4 * res[1] - res[0]) / 3
    scale = np.abs(ours).max()
    np.testing.assert_allclose(extrap, ours, atol=1e-6 * scale)
    np.testing.assert_allclose(res[1], ours, atol=2e-2 * scale)


def test_sinking_ship_rejected():
    m = hulls.box(10.0, 4.0, 2.0)
    with pytest.raises(InputError, match="sinks"):
        hs.equilibrium(m, RHO * 10 * 4 * 2 * 1.01, None)
    with pytest.raises(InputError, match="mass"):
        hs.gz_curve(m, -5.0, [0, 0, 1], [0.1])


def test_heel_sign_convention():
    """Positive heel lifts port (+y): B moves to starboard and GZ > 0 rights it."""
    m = hulls.box(50.0, 10.0, 6.0)
    r = hs.hydrostatics(m, 3.0, heel=0.1)
    assert r.cob[1] < 0
    c = hs.gz_curve(m, RHO * 50 * 10 * 3, [0, 0, 3.0], [0.1, -0.1])
    assert c.gz[0] > 0 and c.gz[1] == pytest.approx(-c.gz[0], abs=1e-12)


def test_cross_curves_box_wall_sided():
    L, B, D = 50.0, 10.0, 8.0
    heels = np.radians([0.0, 5.0, 10.0, 15.0])
    drafts = np.array([2.0, 3.0])
    kn = hs.cross_curves(hulls.box(L, B, D), RHO * L * B * drafts, heels)
    for T, row in zip(drafts, kn):
        BM = B ** 2 / (12 * T)
        np.testing.assert_allclose(row, np.sin(heels) * (T / 2 + BM + BM / 2 * np.tan(heels) ** 2),
                                   atol=1e-9)


def test_wigley_against_capytaine_same_mesh():
    """Capytaine 3.0 on the very same triangles (as degenerate quads): its volume, waterplane
    area, C33 and LCB are exact panel integrals and must agree to round-off; its z_B and
    waterplane second moments use one-point-per-panel quadrature, so C44 and C55 differ by a
    second-order term that shrinks 4x when the mesh is refined 2x."""
    cpt = pytest.importorskip("capytaine")
    L, B, T, D = 100.0, 10.0, 6.25, 10.0
    cog = np.array([1.0, 0.0, 4.0])
    devs = []
    for n in (6, 12):
        w = hulls.wigley(L, B, T, D, n_x=4 * n + 1, n_z=n)
        r = hs.hydrostatics(w, T)
        C = hs.stiffness_matrix(w, mass=r.displacement, cog=cog, draft=T)
        faces4 = np.concatenate([w.faces, w.faces[:, 2:3]], axis=1)
        body = cpt.FloatingBody(mesh=cpt.Mesh(vertices=w.vertices - [0, 0, T], faces=faces4),
                                dofs=cpt.rigid_body_dofs(rotation_center=cog - [0, 0, T]),
                                center_of_mass=cog - [0, 0, T], mass=r.displacement)
        K = body.compute_hydrostatic_stiffness(rho=RHO, g=G).values
        cap = body.compute_hydrostatics(rho=RHO, g=G)
        assert cap["disp_volume"] == pytest.approx(r.volume, rel=1e-12)
        assert cap["waterplane_area"] == pytest.approx(r.waterplane_area, rel=1e-12)
        assert cap["center_of_buoyancy"][0] == pytest.approx(r.cob[0], abs=1e-9)
        assert K[2, 2] == pytest.approx(C[2, 2], rel=1e-12)
        devs.append(abs(K[[3, 4], [3, 4]] / C[[3, 4], [3, 4]] - 1))
    assert np.all(devs[1] < 2e-3)
    assert np.all(devs[0] / devs[1] > 3.0)


def test_bad_inputs_named():
    m = hulls.box(10.0, 4.0, 2.0)
    with pytest.raises(InputError, match="draft"):
        hs.hydrostatics(m, float("nan"))
    with pytest.raises(InputError, match="cog"):
        hs.equilibrium(m, RHO * 10.0, [0.0, float("nan"), 1.0])
    with pytest.raises(InputError, match="heels"):
        hs.gz_curve(m, RHO * 10.0, [0, 0, 1.0], [0.1, float("inf")])
    with pytest.raises(InputError, match="out of the water"):
        hs.hydrostatics(m, -1.0)
