"""Type stubs of dcshape (the C++ module _dcshape). Shapes are written (N, 2) etc.; coordinates
are display pixels (x right, y down), stop colours 0..255, images float32 R, G, B in [0, 1]."""

import os
from typing import Callable, Iterator, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
F64 = npt.NDArray[np.float64]
F32 = npt.NDArray[np.float32]
U8 = npt.NDArray[np.uint8]
XY = Tuple[float, float]

class Error(RuntimeError):
    """A failure reported by the library; str(e) is its message verbatim (names the file, the place)."""

class Cancelled(Error):
    """A bind or trace cancelled by its progress callable (messages 'cancelled', 'trace cancelled')."""

# --- documents --------------------------------------------------------------------------------

class Path:
    """m cubic segments (3m+1 control points) with colour and blur stops. From doc.paths[i] it
    refers to that document's path; dcshape.Path() is a free path."""
    def __init__(self, points: Optional[ArrayLike] = None) -> None: ...
    points: F64
    """(3m+1, 2) view of the control points, pixels; same-length assignment writes in place."""
    left_colors: F64
    """(K, 4) view: u in [0, m], r, g, b in [0, 255]."""
    right_colors: F64
    """(K, 4) view: u, r, g, b."""
    blur: F64
    """(K, 2) view: u in [0, m], sigma >= 0 (canvas pixels)."""
    left_neumann: bool
    right_neumann: bool
    groups: list[str]
    """A copy; assign a list to change it."""
    @property
    def segment_count(self) -> int: ...
    def segment(self, s: int) -> F64:
        """(4, 2) copy of segment s's control points."""
    def eval(self, u: float) -> XY:
        """Point at u in [0, m] (clamped), pixels."""
    def is_closed(self, tol: float = 0.5) -> bool: ...
    def left_color(self, u: float) -> Tuple[float, float, float]: ...
    def right_color(self, u: float) -> Tuple[float, float, float]: ...
    def blur_at(self, u: float) -> float: ...
    def normalize_stops(self) -> None: ...
    def copy(self) -> Path: ...
    def __eq__(self, other: object) -> bool: ...

class PathList(Sequence[Path]):
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Path: ...  # type: ignore[override]
    def __delitem__(self, i: int) -> None: ...
    def __iter__(self) -> Iterator[Path]: ...
    def append(self, path: Path) -> None:
        """Appends a copy (the junction structure is not updated: see Document.find_junctions)."""

class Junction:
    @property
    def ends(self) -> list[Tuple[int, bool]]:
        """(path, at_end): at_end False is point 0, True the last point."""
    @property
    def position(self) -> XY: ...
    @property
    def smooth_pairs(self) -> list[Tuple[int, int]]: ...
    @property
    def smooth(self) -> bool: ...

class Joint:
    @property
    def path(self) -> int: ...
    @property
    def index(self) -> int:
        """Between segments index-1 and index; its point is points[3 * index]."""
    @property
    def smooth(self) -> bool: ...

class Document:
    """A canvas of width x height pixels and its paths."""
    def __init__(self, width: int = 0, height: int = 0) -> None: ...
    width: int
    height: int
    background: Tuple[float, float, float]
    """(r, g, b) 0..255: what a canvas no curve crosses renders as ((0, 0, 0) unless set; a traced
    picture without edges is this alone). Set from any three numbers 0..255; saved in CurveSetXML
    as dcshape_background="#rrggbb" (rounded)."""
    @property
    def paths(self) -> PathList: ...
    @property
    def warnings(self) -> list[str]:
        """What load() skipped or repaired."""
    @property
    def format(self) -> str: ...
    @property
    def junctions_stored(self) -> bool: ...
    @property
    def junctions(self) -> list[Junction]: ...
    @property
    def joints(self) -> list[Joint]: ...
    def find_junctions(self, distance_tolerance: float = 0.5, angle_tolerance_deg: float = 5.0) -> None: ...
    @property
    def segment_count(self) -> int: ...
    @property
    def point_count(self) -> int: ...
    def control_bounds(self) -> Optional[Tuple[XY, XY]]: ...
    def all_points(self) -> F64:
        """(P, 2) copy of every control point, path by path (Deformer.update's order)."""
    def set_all_points(self, points: ArrayLike) -> None:
        """Writes (P, 2) points into the paths in place."""
    def path_offsets(self) -> npt.NDArray[np.int64]:
        """(#paths + 1,): path i is rows offsets[i]:offsets[i+1] of all_points()."""
    def copy(self) -> Document: ...
    def __eq__(self, other: object) -> bool: ...

def load(path: str) -> Document:
    """Reads CurveSetXML, SceneXML, .dvg or .mvg (by content). Raises Error. GIL released."""
def parse(data: bytes, name: str = "<bytes>") -> Document: ...
def save(doc: Document, path: str) -> list[str]:
    """Writes atomically: .dvg / .mvg in those formats, any other name CurveSetXML. Returns what
    the format could not hold (empty for CurveSetXML). Raises Error for a document that could not
    be read back."""

# --- rendering --------------------------------------------------------------------------------

class Renderer:
    """Keeps buffers and the last solution: the next render after a small change starts warm."""
    def __init__(self, threads: int = 0) -> None: ...
    def render(
        self,
        doc: Document,
        *,
        width: int = 0,
        height: int = 0,
        scale: float = 1.0,
        blur: bool = True,
        antialias: bool = True,
        warm_start: bool = True,
        window: Optional[Tuple[int, int, int, int]] = None,
    ) -> F32:
        """(H, W, 3) float32 in [0, 1], owning its pixels (no copy). window: (x, y, w, h) output pixels."""
    def stats(self) -> dict[str, Union[int, float, bool]]: ...
    def reset_warm_start(self) -> None: ...
    @property
    def threads(self) -> int: ...

def render(
    doc: Document,
    width: int = 0,
    height: int = 0,
    blur: bool = True,
    *,
    scale: float = 1.0,
    antialias: bool = True,
    threads: int = 0,
) -> F32:
    """A cold one-shot render as `dcshape render`: (H, W, 3) float32, R, G, B in [0, 1]."""
def to_rgb8(image: ArrayLike) -> U8:
    """(H, W, 3|4) floats -> (H, W, 3) uint8, as the PNG writer rounds."""
def write_png(path: str, image: ArrayLike) -> None:
    """(H, W, 3|4) uint8, or floats in [0, 1] (rounded as to_rgb8); written atomically."""
def read_png(path: str) -> U8:
    """(H, W, 3) uint8 RGB."""

# --- rigs ---------------------------------------------------------------------------------------

class PointHandle:
    def __init__(
        self, rest: ArrayLike, translate: ArrayLike = (0.0, 0.0), rotate_deg: float = 0.0, scale: float = 1.0, pin: bool = False
    ) -> None: ...
    rest: XY
    translate: XY
    rotate_deg: float
    scale: float
    pin: bool
    def apply(self, p: ArrayLike) -> XY: ...

class Cage:
    def __init__(self, rest: ArrayLike, target: Optional[ArrayLike] = None) -> None: ...
    rest: F64
    """(C, 2) copy."""
    target: F64
    """(C, 2) copy ((0, 2): the same as rest)."""

class Rig:
    """Point handles and/or a cage; weight functions: cage vertices first, then point handles."""
    def __init__(self, handles: Sequence[PointHandle] = ..., cage: Optional[Cage] = None, region: Sequence[int] = ...) -> None: ...
    handles: list[PointHandle]
    """Copies: change one, then assign the list back (or use set_handle)."""
    cage: Cage
    region: list[int]
    def set_handle(
        self, i: int, *, translate: Optional[ArrayLike] = None, rotate_deg: Optional[float] = None, scale: Optional[float] = None
    ) -> None: ...
    @property
    def handle_count(self) -> int: ...
    @property
    def has_cage(self) -> bool: ...
    def handle_rest(self, i: int) -> XY: ...
    def transforms(self) -> F64:
        """(handle_count, 2, 3) affine maps [[m00, m01, tx], [m10, m11, ty]] as posed, pixels."""
    def to_json(self) -> str: ...

def load_rig(path: str) -> Rig: ...
def parse_rig(text: str, name: str = "rig") -> Rig: ...
def save_rig(rig: Rig, path: str) -> None: ...
def check_rig(doc: Document, rig: Rig, margin: float = 10.0, name: str = "rig") -> None:
    """Raises Error unless the rig can be bound to doc (what `dcshape rig init` checks)."""
def grid_handles(doc: Document, m: int, seed: int = 42) -> Rig: ...
def random_handles(doc: Document, m: int, seed: int = 42) -> Rig: ...
def cluster_handles(doc: Document, m: int, seed: int = 42) -> Rig: ...
def ellipse_cage(doc: Document, n: int, margin: float = 10.0) -> Rig: ...
def default_cage(doc: Document, margin: float = 10.0) -> Rig: ...

# --- binding and deformation ----------------------------------------------------------------

class BindOptions:
    def __init__(self) -> None: ...
    samples_per_segment: int
    merge_tolerance: float
    merge_growth: float
    merge_max: float
    min_angle_deg: float
    max_edge: float
    margin: float
    at_control_points: bool
    region_anchors: bool
    threads: int
    partition: str
    """'normalize' or 'joint'."""

class Binding:
    @property
    def handle_count(self) -> int: ...
    @property
    def vertices(self) -> F64:
        """(#V, 2) read-only view, pixels."""
    @property
    def triangles(self) -> npt.NDArray[np.int32]:
        """(#F, 3) read-only view."""
    @property
    def weights(self) -> F64:
        """(#V, handle_count) read-only view, in [0, 1], rows sum to one."""
    @property
    def handle_vertices(self) -> list[int]: ...
    @property
    def sample_count(self) -> int: ...
    @property
    def region(self) -> list[int]: ...
    @property
    def from_cache(self) -> bool: ...
    @property
    def report(self) -> dict[str, object]: ...
    def matches(self, doc: Document, rig: Rig) -> bool: ...
    def save(self, path: str) -> None: ...

Progress = Callable[[str, int, int], Optional[bool]]

def bind(
    doc: Document, rig: Rig, *, options: Optional[BindOptions] = None, progress: Optional[Progress] = None, name: str = "rig"
) -> Binding:
    """Bounded biharmonic weights of the rig on doc. progress(stage, done, total) -> False (or
    raising) cancels: Cancelled (or that exception) is raised. GIL released while computing."""
def load_or_bind(
    doc: Document,
    rig: Rig,
    cache_path: str,
    *,
    options: Optional[BindOptions] = None,
    progress: Optional[Progress] = None,
    name: str = "rig",
) -> Binding: ...
def load_binding(path: str) -> Binding: ...
def default_binding_path(rig_path: str) -> str: ...

class Deformer:
    """Handle transforms -> every control point (skinning + refit as one sparse linear map)."""
    def __init__(self, doc: Document, binding: Binding, *, snap: bool = False, threads: int = 2) -> None: ...
    @property
    def handle_count(self) -> int: ...
    @property
    def point_count(self) -> int: ...
    def update(self, transforms: ArrayLike) -> F64:
        """transforms (H, 2, 3) or (H, 3, 3) -> (P, 2) copy of all control points, pixels."""
    def update_view(self, transforms: ArrayLike) -> F64:
        """As update, as a read-only view of the deformer's buffer (overwritten by the next update)."""
    def deform(self, transforms: ArrayLike) -> Document: ...
    def apply(self, points: ArrayLike, doc: Document) -> None: ...
    def deform_samples(self, transforms: ArrayLike) -> F64: ...
    def accuracy(self, deformed: Document, transforms: ArrayLike) -> dict[str, object]: ...
    def stats(self) -> dict[str, object]: ...

# --- local editing -------------------------------------------------------------------------------

class Pick:
    @property
    def kind(self) -> str:
        """'nothing', 'simulation point', 'curve point', 'joint', 'junction' or 'path end'."""
    @property
    def found(self) -> bool: ...
    @property
    def path(self) -> int: ...
    @property
    def segment(self) -> int: ...
    @property
    def t(self) -> float: ...
    @property
    def point(self) -> int: ...
    @property
    def junction(self) -> int: ...
    @property
    def position(self) -> XY: ...
    @property
    def distance(self) -> float: ...

class LocalEditor:
    def __init__(
        self,
        doc: Document,
        *,
        mode: str = "follow",
        radius: float = 8.0,
        end_radius: float = 3.0,
        keep_smooth: bool = True,
        keep_angles: bool = True,
    ) -> None: ...
    @property
    def document(self) -> Document: ...
    def pick(self, q: ArrayLike) -> Pick: ...
    def begin_drag(self, q: ArrayLike) -> Pick: ...
    def move_drag(self, cursor: ArrayLike) -> None: ...
    def end_drag(self) -> bool: ...
    def cancel_drag(self) -> None: ...
    @property
    def dragging(self) -> bool: ...
    def drag(self, from_: ArrayLike, to: ArrayLike) -> Pick: ...
    def undo(self) -> bool: ...
    def redo(self) -> bool: ...
    @property
    def can_undo(self) -> bool: ...
    @property
    def can_redo(self) -> bool: ...
    def document_changed(self) -> None: ...

# --- authoring ops and keyframe animations ------------------------------------------------------

def apply_ops(doc: Document, ops: Union[str, dict, Sequence[dict]], name: str = "<ops>") -> list[dict]:
    """Runs authoring ops on doc in place, as `dcshape apply` does: ops is the ops file's text,
    its object ({'version': 1, 'ops': [...]}) or the list of ops. Returns one dict per op.
    Raises Error naming `name` and the op (doc unchanged); BufferError while views are alive."""

class Animation:
    """Keyframes of a rig's handles and cage vertices, interpolated between (seconds)."""
    @property
    def fps(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def length(self) -> float: ...
    @property
    def frame_count(self) -> int: ...
    @property
    def key_times(self) -> list[float]: ...
    @property
    def document(self) -> str: ...
    @property
    def rig(self) -> Rig: ...
    def pose_at(self, t: float) -> Rig: ...
    def to_json(self) -> str: ...

def load_animation(path: str) -> Animation:
    """Reads an animation file. Raises Error naming the file and the field. GIL released."""
def parse_animation(text: str, name: str = "<animation>", folder: str = ".") -> Animation: ...

class AnimationFrames:
    """Each frame's document (the rest document deformed by the pose at k / fps) and its render,
    warm from the frame before, as `dcshape animate` makes them. GIL released."""
    def __init__(self, rest: Document, animation: Animation, binding: Binding, *, threads: int = 0) -> None: ...
    @property
    def frame_count(self) -> int: ...
    def document(self, frame: int) -> Document: ...
    def render(self, frame: int, *, width: int = 0, height: int = 0, scale: float = 1.0, blur: bool = True) -> F32: ...

# --- tracing -------------------------------------------------------------------------------------

# What trace() returns beside the document: `dcshape trace --json`'s keys, and the render (a stub
# only: at run time a plain dict).
_TraceReport = TypedDict(
    "_TraceReport",
    {
        "paths": int,
        "segments": int,
        "closed_paths": int,
        "junctions": int,
        "color_stops": int,
        "blur_stops": int,
        "edge_pixels": int,  # pixels on an edge (after hysteresis)
        "chains": int,  # chains of edge pixels linked, before the segment budget
        "chains_kept": int,
        "fit_iterations": int,  # LSQR iterations of both colour fits
        "psnr": float,  # dB, the render against the picture (8-bit RGB); inf for a perfect trace
        "ssim": float,  # mean SSIM over R, G, B
        "times_ms": dict[str, float],  # {stage: ms}: edges, chains, curves, blur, colours, score
        "total_ms": float,
        "width": int,
        "height": int,
        "detail": float,  # the level used (0.5, or 1 with max_segments, when detail was None)
        "render": U8,  # (H, W, 3): the document's render (what psnr and ssim compare), owning its memory
    },
)

TraceProgress = Callable[[str, float], Optional[bool]]

def trace(
    image_or_path: Union[str, os.PathLike[str], npt.NDArray[np.uint8], npt.NDArray[np.uint16], F32, F64],
    max_segments: Optional[int] = None,
    detail: Optional[float] = None,
    blur: bool = True,
    threads: int = 0,
    background: Union[Tuple[float, float, float], str] = (255, 255, 255),
    progress: Optional[TraceProgress] = None,
    fit_colours: bool = True,
    max_pixels: int = 16 * 1024 * 1024,
) -> Tuple[Document, _TraceReport]:
    """Traces a picture into a document (canvas W x H = the picture's pixels), as `dcshape trace`.

    image_or_path: a PNG or JPEG file (at most max_pixels width x height), or an array (H, W) grey,
    (H, W, 3) RGB or (H, W, 4) RGBA (alpha composited over background), uint8 0..255, uint16
    0..65535 or float32/float64 0..1 (clamped; NaN refused), any strides, at least 2 x 2.
    max_segments >= 1 (None: no budget); detail 0..1 (None: 0.5, or 1 with max_segments);
    background (r, g, b) 0..255 or '#rrggbb'. progress(stage, done) with stage 'edges', 'chains',
    'curves', 'blur', 'colours' (per fit iteration), 'score', 'done' and done 0..1 non-decreasing:
    False cancels (Cancelled), an exception propagates. The GIL is released while tracing.
    Raises Error (naming the file), ValueError / TypeError for bad arguments."""
