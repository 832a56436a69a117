#!/usr/bin/env python3
"""Trace a photo into a diffusion curve image: trace_photo.py PICTURE OUT_DIR [--max-segments N] [--detail D].

Writes OUT_DIR/NAME.xml (the document, CurveSetXML: the file `dcshape trace PICTURE -o NAME.xml`
writes with the same options) and OUT_DIR/NAME.png (its render), and prints the trace's report:
what the document holds, how close its render is to the photo (PSNR, SSIM) and where the time
went. Progress goes to stderr; Ctrl-C between two progress reports cancels the trace.

    PYTHONPATH=build/release/python python3 python/examples/trace_photo.py data/photos/coffee.png /tmp/traced
"""

import argparse
import pathlib
import sys

import dcshape


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("picture", type=pathlib.Path, help="a PNG or JPEG")
    ap.add_argument("output", type=pathlib.Path, help="folder for NAME.xml and NAME.png (made if missing)")
    ap.add_argument("--max-segments", type=int, default=0, help="segment budget (0: as many as --detail finds)")
    ap.add_argument("--detail", type=float, default=None, help="0 (strong edges only) .. 1 (every faint edge)")
    ap.add_argument("--threads", type=int, default=0, help="worker threads (0: all cores)")
    args = ap.parse_args(argv)

    def progress(stage, done):  # called with the GIL, between the tracer's steps
        print(f"\rtracing: {stage:<8} {100 * done:3.0f} %", end="", file=sys.stderr, flush=True)

    try:
        doc, report = dcshape.trace(
            args.picture, max_segments=args.max_segments, detail=args.detail, threads=args.threads, progress=progress
        )
    except dcshape.Error as e:  # a picture that cannot be read or traced
        print(f"\n{e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # raised in progress(): the trace stops at its next step
        print("\ncancelled", file=sys.stderr)
        return 130
    print(file=sys.stderr)

    args.output.mkdir(parents=True, exist_ok=True)
    xml = args.output / (args.picture.stem + ".xml")
    png = args.output / (args.picture.stem + ".png")
    dcshape.save(doc, str(xml))
    dcshape.write_png(str(png), report["render"])  # (H, W, 3) uint8, as `dcshape trace --png` writes it

    print(f"traced   {args.picture} ({report['width']} x {report['height']}, detail {report['detail']:g})")
    print(
        f"wrote    {xml}: {report['paths']} paths ({report['closed_paths']} closed), {report['segments']} segments, "
        f"{report['junctions']} junctions, {report['color_stops']} colour stops, {report['blur_stops']} blur stops"
    )
    print(f"wrote    {png} (its render)")
    print(f"fidelity PSNR {report['psnr']:.2f} dB, SSIM {report['ssim']:.3f}")
    print(
        f"found    {report['edge_pixels']} edge pixels, {report['chains']} chains, {report['chains_kept']} kept; "
        f"{report['fit_iterations']} colour-fit iterations"
    )
    stages = ", ".join(f"{stage} {ms:.0f}" for stage, ms in report["times_ms"].items())
    print(f"time     {report['total_ms'] / 1000:.2f} s ({stages} ms)")
    if not doc.paths:
        print(f"no edges: the picture is its mean colour, Document.background = {doc.background}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
