"""The camera renderer's numba entry point: one call draws a whole frame.

`trace_ground` casts every pixel's ray at the ground (carpet, lines, floor) or the hall
(`render_ground`); `trace_boxes` / `trace_cylinders` / `trace_ball` overwrite the pixels where
a nearer surface is hit (`render_objects`); `expose` applies the illuminant and the camera and
`encode` the gamma, YUV, saturation and noise (`render_develop`). Scene layout: `render_scene`.
"""

from __future__ import annotations

from numba import njit

from spqr.sim.lighting import L_BLUR_U, L_BLUR_V
from spqr.sim.render_develop import encode, expose, motion_blur
from spqr.sim.render_ground import trace_ground
from spqr.sim.render_objects import shade_shadows, trace_ball, trace_boxes, trace_cylinders


@njit(nogil=True)  # not cached: numba cannot see changes in the kernels it calls from other modules
def draw_frame(cam, au, bv, lens, ground, cells, hall, static_boxes, cylinders, robot_boxes,
               ball, reflectance, light, spots, vignette, table, material_label, depth,
               material, objects, shade, hitx, hity, linear, blurred, yuv, labels) -> None:
    """One whole frame: trace every surface, shadows under the robots, expose, blur if the
    camera moved, encode."""
    trace_ground(cam, au, bv, lens, ground, cells, hall, depth, material, objects, shade,
                 hitx, hity)
    trace_boxes(cam, au, bv, lens, static_boxes, depth, material, objects, shade, hitx, hity)
    trace_boxes(cam, au, bv, lens, robot_boxes, depth, material, objects, shade, hitx, hity)
    trace_cylinders(cam, au, bv, lens, cylinders, depth, material, objects, shade, hitx, hity)
    trace_ball(cam, au, bv, lens, ball, ground, depth, material, objects, shade, hitx, hity)
    shade_shadows(cam, lens, robot_boxes, material, shade, hitx, hity)
    h = depth.shape[0]
    if abs(light[L_BLUR_U]) + abs(light[L_BLUR_V]) >= 0.5:
        expose(material, shade, hitx, hity, reflectance, light, spots, vignette, linear, 0, h)
        motion_blur(linear, light, blurred)
        encode(blurred, material, light, table, material_label, yuv, labels, 0, h)
        return
    for j in range(h):  # row by row: each row's signal is encoded while still in cache
        expose(material, shade, hitx, hity, reflectance, light, spots, vignette, linear, j, j + 1)
        encode(linear, material, light, table, material_label, yuv, labels, j, j + 1)
