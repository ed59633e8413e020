"""Offscreen video of a simulation record: the hull in its animated sea, with floodwater levels.

The record (see :mod:`mjship.io.records`) carries the ship file text (``attrs["ship_toml"]``),
the pose of G over time (``position``, ``quaternion``) and the sea (``wave_*`` variables). A
visual-only MuJoCo model is built from the Ship (:mod:`mjship.render.visual`); for each frame the
pose is interpolated (:mod:`mjship.render.pose`), the sea heights are evaluated on the height
field (:mod:`mjship.render.sea`), floodwater is drawn as scene triangles
(:mod:`mjship.render.floodwater`) and the frames are written to MP4 or GIF
(:mod:`mjship.render.video`). Method notes: docs/theory/rendering.md.

Importing this package sets ``MUJOCO_GL=egl`` when unset, before ``mujoco`` is imported
(:mod:`mjship.render.context`).
"""
from __future__ import annotations

# context first: it sets MUJOCO_GL before anything imports mujoco
from mjship.render.context import _gl_context_class, _Offscreen  # noqa: F401  isort: skip
from mjship.render.floodwater import (WATER_RGBA, _cap, _Floodwater,  # noqa: F401
                                      triangle_geoms, water_triangles)
from mjship.render.pose import (_record_quaternions, _smooth_heading,  # noqa: F401
                                frame_times, interpolate_pose, slerp)
from mjship.render.sea import (SEA_RESOLUTION, SeaSurface, _sea_amplitude_bound,  # noqa: F401
                               _sea_patch_geometry)
from mjship.render.video import (X264_PRESETS, VideoOptions, _overlay_text,  # noqa: F401
                                 render_frames, render_record)
from mjship.render.visual import (BOTTOM_RGBA, CAMERAS, HULL_RGBA, OCEAN_RGBA,  # noqa: F401
                                  SEA_RGBA, _camera, _split_at_waterline, build_visual_model)

__all__ = ["CAMERAS", "SEA_RESOLUTION", "HULL_RGBA", "BOTTOM_RGBA", "SEA_RGBA", "OCEAN_RGBA",
           "WATER_RGBA", "SeaSurface", "build_visual_model", "frame_times", "interpolate_pose",
           "render_frames", "render_record", "slerp", "triangle_geoms", "water_triangles",
           "VideoOptions", "X264_PRESETS"]
