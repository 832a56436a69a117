#!/usr/bin/env python3
"""What calling dcshape from Python costs: a warm render and a deformer update, timed from a
Python loop beside the same calls looped in C++ in the same run (dcshape._bench, the baseline).

    PYTHONPATH=build/release/python python3 bench/python_overhead.py [--renders N] [--updates N] [--rounds R]

On data/examples/poivron.xml with its rig (data/examples/rigs/poivron_points.json, 8 handles):
the renders go back and forth along a drag from the rest document to the rig's pose in
--steps frames at the canvas size (512^2), each starting warm from the one before, as in the
editor; the updates are Deformer.update_view
(zero-copy, the deformer's own buffer) and Deformer.update (a new array each call). Rounds
alternate Python and C++ so that a change of the machine's load falls on both; the figures are
medians over all rounds. The issue's targets: renders within 5 % of C++, the zero-copy update
within 2x.
"""

import argparse
import os
import pathlib
import platform
import statistics
import sys
import time

import dcshape

DATA = pathlib.Path(os.environ.get("DCSHAPE_DATA_DIR", pathlib.Path(__file__).resolve().parents[1] / "data"))


def python_median(call, n):
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        call()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--renders", type=int, default=40, help="warm renders per round and side")
    ap.add_argument("--updates", type=int, default=2000, help="updates per round and side")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--steps", type=int, default=30, help="frames of the drag from rest to the pose")
    ap.add_argument("--document", default=str(DATA / "examples" / "poivron.xml"))
    ap.add_argument("--rig", default=str(DATA / "examples" / "rigs" / "poivron_points.json"))
    args = ap.parse_args(argv)

    doc = dcshape.load(args.document)
    rig = dcshape.load_rig(args.rig)
    deformer = dcshape.Deformer(doc, dcshape.bind(doc, rig))
    T = rig.transforms()
    identity = T.copy()
    identity[:] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    path = [k / (args.steps - 1) for k in range(args.steps)]
    path += path[-2:0:-1]  # there and back: no jump when the cycle starts again
    docs = [deformer.deform(identity + s * (T - identity)) for s in path]
    renderer = dcshape.Renderer()
    for d in docs:  # warm up: buffers, hierarchy, a solution to start from
        renderer.render(d)

    frame = [0]

    def python_render():
        renderer.render(docs[frame[0] % len(docs)])
        frame[0] += 1

    rows = {"render (warm)": ([], []), "update_view": ([], []), "update (copy)": ([], [])}
    for _ in range(args.rounds):
        frame[0] = 0  # as the C++ loop: from docs[0]
        rows["render (warm)"][0].append(python_median(python_render, args.renders))
        rows["render (warm)"][1].append(dcshape._bench.render_warm(renderer, docs, args.renders))
        rows["update_view"][0].append(python_median(lambda: deformer.update_view(T), args.updates))
        rows["update_view"][1].append(dcshape._bench.update(deformer, T, args.updates))
        rows["update (copy)"][0].append(python_median(lambda: deformer.update(T), args.updates))
        rows["update (copy)"][1].append(dcshape._bench.update(deformer, T, args.updates))

    print(f"# dcshape from Python vs C++, {pathlib.Path(args.document).name} ({doc.width} x {doc.height}, "
          f"{doc.segment_count} segments, {rig.handle_count} handles, {deformer.point_count} control points)")
    print(f"# {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, renderer threads "
          f"{renderer.threads}, Python {platform.python_version()}; medians of {args.rounds} rounds")
    print(f"{'call':<16} {'Python':>12} {'C++':>12} {'ratio':>8}")
    for name, (py, cpp) in rows.items():
        p, c = statistics.median(py), statistics.median(cpp)
        unit, scale = ("ms", 1e3) if p > 1e-3 else ("us", 1e6)
        print(f"{name:<16} {p * scale:>9.3f} {unit} {c * scale:>9.3f} {unit} {p / c:>7.3f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
