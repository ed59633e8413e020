"""OpenGL backend selection and the offscreen framebuffer.

Importing this module sets ``MUJOCO_GL=egl`` when the user has not chosen a backend: it must run
before ``import mujoco``, which picks its GL backend at import time (EGL through Mesa works
without a display, on a CPU). If ``mujoco`` was imported earlier with ``MUJOCO_GL`` unset, the EGL
context class is used directly.
"""
from __future__ import annotations

import os
import sys

_USER_GL = os.environ.get("MUJOCO_GL")
if _USER_GL is None:
    # Must happen before ``import mujoco``: MuJoCo picks its GL backend at import time.
    os.environ["MUJOCO_GL"] = "egl"
_MUJOCO_WAS_IMPORTED = "mujoco" in sys.modules

import mujoco  # noqa: E402
import numpy as np  # noqa: E402


def _gl_context_class():
    """The GLContext class to use: the user's MUJOCO_GL choice, else EGL."""
    if _USER_GL is None and _MUJOCO_WAS_IMPORTED:
        try:
            from mujoco.egl import GLContext
        except ImportError as exc:  # e.g. PYOPENGL_PLATFORM already set to something else
            raise RuntimeError(
                "offscreen rendering needs EGL, but mujoco was imported before mjship.render "
                f"with another OpenGL platform ({exc}); set MUJOCO_GL=egl before starting") from exc
        return GLContext
    return mujoco.GLContext


class _Offscreen:
    """An offscreen framebuffer with its scene, camera and the model's GPU resources.

    The model's offscreen buffer settings (``vis.global_.offwidth/offheight``,
    ``vis.quality.offsamples``) are set to ``width`` x ``height`` (or ``buffer``) and
    ``samples``: the model is the visual one of :func:`mjship.render.visual.build_visual_model`,
    drawn only here.
    """

    def __init__(self, model, width, height, max_extra_geoms=0, samples=0, buffer=None):
        # The framebuffer is the frame's size (the builder's 1920x1080 costs clearing and
        # resolving pixels that are never read) and by default not multisampled: on llvmpipe 4x
        # MSAA triples the rasterising + readback time (~12 -> ~43 ms CPU a 640x480 frame).
        # ``buffer`` (width, height), at least the frame's, is for comparisons (benchmarks).
        bw, bh = (width, height) if buffer is None else (max(buffer[0], width),
                                                          max(buffer[1], height))
        model.vis.global_.offwidth = int(bw)
        model.vis.global_.offheight = int(bh)
        model.vis.quality.offsamples = int(samples)
        self.gl = _gl_context_class()(width, height)
        self.gl.make_current()
        self.con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self.con)
        self.scn = mujoco.MjvScene(model, maxgeom=model.ngeom + 50 + max_extra_geoms)
        self.scn.flags[mujoco.mjtRndFlag.mjRND_FOG] = 1
        for flag in (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION):
            self.scn.flags[flag] = 0     # extra passes that barely show on a sea; none cast or mirror
        self.opt = mujoco.MjvOption()
        self.cam = mujoco.MjvCamera()
        self.cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.pert = mujoco.MjvPerturb()
        self.rect = mujoco.MjrRect(0, 0, width, height)
        self.rgb = np.empty((height, width, 3), dtype=np.uint8)

    def upload_hfield(self, model, hfield_id):
        """Copy the model's height field ``hfield_id`` to the GPU (after editing hfield_data)."""
        mujoco.mjr_uploadHField(model, self.con, hfield_id)

    def render(self, model, data, extra_geoms=(), text=None):
        """RGB frame of the scene; ``extra_geoms`` (type, size, pos, mat, rgba[, emission])
        are drawn too, ``text`` (labels, values) goes in the top-left corner."""
        mujoco.mjv_updateScene(model, data, self.opt, self.pert, self.cam,
                               mujoco.mjtCatBit.mjCAT_ALL, self.scn)
        for type_, size, pos, mat, rgba, *emission in extra_geoms:
            if self.scn.ngeom >= self.scn.maxgeom:
                break
            g = self.scn.geoms[self.scn.ngeom]
            mujoco.mjv_initGeom(g, type_, np.asarray(size, float), np.asarray(pos, float),
                                np.asarray(mat, float).ravel(), np.asarray(rgba, np.float32))
            if emission:
                g.emission = emission[0]
            self.scn.ngeom += 1
        mujoco.mjr_render(self.rect, self.scn, self.con)
        if text:
            mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_SHADOW, mujoco.mjtGridPos.mjGRID_TOPLEFT,
                               self.rect, text[0], text[1], self.con)
        mujoco.mjr_readPixels(self.rgb, None, self.rect, self.con)
        return np.flipud(self.rgb).copy()

    def close(self):
        """Free the rendering context and the GL context."""
        self.con.free()
        self.gl.free()
