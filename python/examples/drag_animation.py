#!/usr/bin/env python3
"""Bind a rig, drag one handle along a path over N frames, save each frame as a PNG.

    drag_animation.py DOC.xml RIG.json OUT_DIR [--handle I] [--to DX,DY] [--bow PX] [--frames N] [--width W]

Handle I's translation goes from its rig pose to the pose plus (DX, DY) along an arc that bows
PX pixels to the left of the straight line; every frame is one Deformer.update (all control
points, a sparse product) and one warm Renderer.render (it starts from the frame before), as the
editor does while a handle is dragged. Writes OUT_DIR/frame_0000.png ...

    PYTHONPATH=build/release/python python3 python/examples/drag_animation.py \\
        data/examples/poivron.xml data/examples/rigs/poivron_points.json /tmp/drag --handle 2 --frames 24
"""

import argparse
import math
import pathlib
import sys
import time

import numpy as np

import dcshape


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("document", help="CurveSetXML or SceneXML file")
    ap.add_argument("rig", help="rig file (JSON) with point handles and/or a cage")
    ap.add_argument("output", type=pathlib.Path, help="folder for the frames (made if missing)")
    ap.add_argument("--handle", type=int, default=0, help="weight function dragged (cage vertices first)")
    ap.add_argument("--to", default="60,-40", help="DX,DY: the drag's end relative to the rig's pose, pixels")
    ap.add_argument("--bow", type=float, default=20.0, help="how far the arc bows from the line, pixels")
    ap.add_argument("--frames", type=int, default=24, help="frames, the first at the rig's pose (>= 2)")
    ap.add_argument("--width", type=int, default=0, help="frame width in pixels (0: the canvas's)")
    args = ap.parse_args(argv)

    doc = dcshape.load(args.document)
    rig = dcshape.load_rig(args.rig)
    if not 0 <= args.handle < rig.handle_count:
        ap.error(f"--handle: the rig has {rig.handle_count} weight functions")
    dx, dy = (float(v) for v in args.to.split(","))
    frames = max(2, args.frames)

    def progress(stage, done, total):
        print(f"\rbinding: {stage} {done}/{total}   ", end="", file=sys.stderr, flush=True)

    start = time.perf_counter()
    binding = dcshape.bind(doc, rig, progress=progress)
    print(f"\rbound {binding.handle_count} handles, {binding.vertices.shape[0]} mesh vertices "
          f"in {time.perf_counter() - start:.2f} s", file=sys.stderr)
    deformer = dcshape.Deformer(doc, binding)
    renderer = dcshape.Renderer()
    posed = rig.transforms()  # (H, 2, 3): each weight function's affine map, pixels
    length = math.hypot(dx, dy) or 1.0
    normal = np.array([dy, -dx]) / length  # to the left of the drag on screen (y down)

    args.output.mkdir(parents=True, exist_ok=True)
    for k in range(frames):
        s = k / (frames - 1)
        transforms = posed.copy()
        transforms[args.handle, :, 2] += s * np.array([dx, dy]) + math.sin(math.pi * s) * args.bow * normal
        doc.set_all_points(deformer.update_view(transforms))  # the view needs no copy
        image = renderer.render(doc, width=args.width)
        dcshape.write_png(str(args.output / f"frame_{k:04d}.png"), image)
    print(f"wrote {frames} frames to {args.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
