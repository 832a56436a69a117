"""dcshape: diffusion curve images (Orzan et al. 2008) reshaped by bounded biharmonic weights.

The C++ library's documents, rendering, rigs, binding, global deformation, local editing,
authoring ops, keyframe animations and tracing (pictures into documents);
see docs/python.md. Coordinates are display pixels (x right, y down); colours of stops are
0..255, rendered images float32 R, G, B in [0, 1]. Library failures raise dcshape.Error with
the library's message verbatim.
"""

from ._dcshape import (  # noqa: F401
    Animation,
    AnimationFrames,
    BindOptions,
    Binding,
    Cage,
    Cancelled,
    Deformer,
    Document,
    Error,
    Joint,
    Junction,
    LocalEditor,
    Path,
    PathList,
    Pick,
    PointHandle,
    Renderer,
    Rig,
    _bench,
    apply_ops,
    bind,
    check_rig,
    cluster_handles,
    default_binding_path,
    default_cage,
    ellipse_cage,
    grid_handles,
    load,
    load_animation,
    load_binding,
    load_or_bind,
    load_rig,
    parse,
    parse_animation,
    parse_rig,
    random_handles,
    read_png,
    render,
    save,
    save_rig,
    to_rgb8,
    trace,
    write_png,
)

__all__ = [name for name in dir() if not name.startswith("_")]
