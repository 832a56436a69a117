#!/usr/bin/env python3
"""Render every document of a folder to PNG: batch_render.py IN_DIR OUT_DIR [--width W] [--no-blur].

Every file whose content dcshape reads (CurveSetXML, SceneXML, and the other formats load()
knows) becomes OUT_DIR/NAME.png; files it cannot read are listed and skipped. The images are
those of `dcshape render` (dcshape.render, then dcshape.write_png: the library's PNG writer).

    PYTHONPATH=build/release/python python3 python/examples/batch_render.py data/examples /tmp/pngs
"""

import argparse
import pathlib
import sys
import time

import dcshape


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("input", type=pathlib.Path, help="folder of documents")
    ap.add_argument("output", type=pathlib.Path, help="folder for the PNGs (made if missing)")
    ap.add_argument("--width", type=int, default=0, help="output width in pixels (0: the canvas's)")
    ap.add_argument("--no-blur", action="store_true", help="skip the blur stops")
    args = ap.parse_args(argv)

    args.output.mkdir(parents=True, exist_ok=True)
    rendered, skipped = 0, 0
    for path in sorted(p for p in args.input.iterdir() if p.is_file()):
        try:
            doc = dcshape.load(str(path))
        except dcshape.Error as e:
            print(f"skipped {path.name}: {e}", file=sys.stderr)
            skipped += 1
            continue
        start = time.perf_counter()
        image = dcshape.render(doc, args.width, blur=not args.no_blur)  # (H, W, 3) float32 in [0, 1]
        out = args.output / (path.stem + ".png")
        dcshape.write_png(str(out), image)
        print(f"{path.name} -> {out} ({image.shape[1]} x {image.shape[0]}, {time.perf_counter() - start:.2f} s)")
        rendered += 1
    print(f"{rendered} rendered, {skipped} skipped")
    return 0 if rendered > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
