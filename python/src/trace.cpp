// Tracing (trace/tracer.h): a picture, from a file (formats/picture.h) or a numpy array, into a
// document, with the report `dcshape trace --json` prints.
//
// Index: arguments · pictures from arrays · progress and cancel · the report · trace.
//
// The trace runs without the GIL. Its progress callable is called with the GIL re-acquired, on
// the thread that called trace() (the tracer reports from its own thread, never from a worker);
// returning False, or raising, sets the tracer's cancel flag, which it reads between stages and
// after every colour-fit iteration.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <type_traits>

#include "common.h"
#include "dcshape/formats/picture.h"
#include "dcshape/trace/tracer.h"

namespace dcshape::py {

namespace {

constexpr const char* kAccepted =
    "expected a path (str or os.PathLike) or a numpy array of shape (H, W) (grey), (H, W, 3) (RGB) "
    "or (H, W, 4) (RGBA), dtype uint8 (0..255), uint16 (0..65535), float32 or float64 (0..1)";

// --- arguments ------------------------------------------------------------------------------

// The options, every argument checked before any work (ValueError naming it).
TraceOptions options_from(const pyb::object& max_segments, const pyb::object& detail, bool blur, int threads,
                          const pyb::object& background, bool fit_colours) {
  TraceOptions o;
  if (!max_segments.is_none()) {
    long long n = 0;
    try {
      n = max_segments.cast<long long>();
    } catch (const pyb::cast_error&) {
      throw pyb::type_error("max_segments: expected a whole number of segments, or None (no limit)");
    }
    if (n < 1 || n > (1LL << 30))
      throw pyb::value_error("max_segments is " + std::to_string(n) +
                             ": a budget of at least 1 segment (None: no limit)");
    o.max_segments = int(n);
  }
  if (!detail.is_none()) {
    double d = 0.0;
    try {
      d = detail.cast<double>();
    } catch (const pyb::cast_error&) {
      throw pyb::type_error("detail: expected a number 0..1 or None");
    }
    if (!(d >= 0.0 && d <= 1.0))
      throw pyb::value_error(
          "detail is " + pyb::repr(detail).cast<std::string>() +
          ": expected a number from 0 (strong edges, loose curves) to 1 (faint edges, tight "
          "curves), or None (0.5, or 1 with max_segments)");
    o.detail = d;
  }
  if (threads < 0)
    throw pyb::value_error("threads is " + std::to_string(threads) +
                           ": expected 0 (all cores) or more");
  o.threads = threads;
  o.blur = blur;
  o.fit_colours = fit_colours;
  o.background = to_rgb(background, "background");
  return o;
}

// --- pictures from arrays -------------------------------------------------------------------

// The samples of `a` (any strides, any byte order: forcecast copies) as floats in [0, 1]:
// integers v / max, as the picture reader scales them (so an array of a PNG's values traces as
// the file does), floats clamped. A NaN is refused, naming its pixel.
template <class T>
std::vector<float> unit_samples(const pyb::array& a) {
  auto c = pyb::array_t<T, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  if (!c) throw pyb::error_already_set();
  const T* v = c.data();
  const std::size_t n = std::size_t(c.size());
  std::vector<float> out(n);
  if constexpr (std::is_integral_v<T>) {
    const float max = float(std::numeric_limits<T>::max());
    for (std::size_t i = 0; i < n; ++i) out[i] = float(v[i]) / max;
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isnan(v[i])) {
        const std::size_t per_row =
            std::size_t(a.shape(1)) * (a.ndim() == 3 ? std::size_t(a.shape(2)) : 1);
        const std::size_t per_px = a.ndim() == 3 ? std::size_t(a.shape(2)) : 1;
        std::string at =
            "[" + std::to_string(i / per_row) + ", " + std::to_string(i % per_row / per_px);
        if (a.ndim() == 3) at += ", " + std::to_string(i % per_px);
        throw pyb::value_error("image" + at +
                               "] is NaN: a picture to trace needs numbers (0..1) everywhere");
      }
      out[i] = float(std::clamp(v[i], T(0), T(1)));  // +-inf clamp to 1 and 0
    }
  }
  return out;
}

// An (H, W), (H, W, 3) or (H, W, 4) array as a Picture: grey repeated in R, G, B (as the reader
// does for a grey PNG); the fourth channel its alpha, composited over the background by trace().
Picture picture_from(const pyb::array& a, long long max_pixels) {
  const char kind = a.dtype().kind();
  const pyb::ssize_t size = a.itemsize();
  const bool known =
      (kind == 'u' && (size == 1 || size == 2)) || (kind == 'f' && (size == 4 || size == 8));
  if (!known)
    throw pyb::type_error("image_or_path: an array of dtype " +
                          pyb::str(a.dtype()).cast<std::string>() + ": " + kAccepted);
  const int channels = a.ndim() == 2 ? 1 : a.ndim() == 3 ? int(a.shape(2)) : 0;
  if (channels != 1 && channels != 3 && channels != 4) {
    std::string shape = "(";
    for (pyb::ssize_t d = 0; d < a.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(a.shape(d));
    throw pyb::value_error("image_or_path: an array of shape " + shape +
                           (a.ndim() == 1 ? ",)" : ")") + ": " + kAccepted);
  }
  const pyb::ssize_t h = a.shape(0), w = a.shape(1);
  if (h < 2 || w < 2)
    throw pyb::value_error("image_or_path: a picture of " + std::to_string(w) + " × " +
                           std::to_string(h) +
                           " pixels (W × H) is too small to trace (at least 2 × 2)");
  if (double(w) * double(h) > double(max_pixels))
    throw pyb::value_error("image_or_path: a picture of " + std::to_string(w) + " × " +
                           std::to_string(h) + " pixels is over max_pixels (" +
                           std::to_string(max_pixels) + ")");
  std::vector<float> s =
      kind == 'f' ? (size == 4 ? unit_samples<float>(a) : unit_samples<double>(a))
                  : (size == 1 ? unit_samples<std::uint8_t>(a) : unit_samples<std::uint16_t>(a));
  Picture p;
  p.width = int(w);
  p.height = int(h);
  p.format = "array";
  p.bit_depth = kind == 'f' ? 32 : int(size) * 8;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  if (channels == 3) {
    p.rgb = std::move(s);
    p.colour_type = "RGB";
    return p;
  }
  p.rgb.resize(n * 3);
  if (channels == 4) p.alpha.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float* px = &s[i * std::size_t(channels)];
    for (int c = 0; c < 3; ++c) p.rgb[i * 3 + std::size_t(c)] = channels == 1 ? px[0] : px[c];
    if (channels == 4) p.alpha[i] = px[3];
  }
  p.colour_type = channels == 1 ? "grey" : "RGBA";
  return p;
}

bool is_path(const pyb::handle& obj) {
  return pyb::isinstance<pyb::str>(obj) || pyb::hasattr(obj, "__fspath__");
}

// --- progress and cancel --------------------------------------------------------------------

// What the progress callable said: once it returned False or raised, the trace is cancelled and
// the callable is not called again (its exception kept for the caller to raise).
struct ProgressState {
  pyb::object callable;
  std::atomic<bool> cancel{false};
  bool asked_to_cancel = false;
  std::exception_ptr raised;
};

std::function<void(const std::string&, double)> trace_progress(ProgressState& st) {
  if (st.callable.is_none()) return {};
  return [&st](const std::string& stage, double done) {
    pyb::gil_scoped_acquire gil;
    if (st.asked_to_cancel || st.raised) return;
    try {
      pyb::object r = st.callable(stage, done);
      if (!r.is_none() && !r.cast<bool>()) st.asked_to_cancel = true;
    } catch (...) {
      st.raised = std::current_exception();
    }
    if (st.asked_to_cancel || st.raised) st.cancel.store(true, std::memory_order_relaxed);
  };
}

pyb::dict report_dict(const TraceReport& r) {
  pyb::dict d;
  d["paths"] = r.paths;
  d["segments"] = r.segments;
  d["closed_paths"] = r.closed_paths;
  d["junctions"] = r.junctions;
  d["color_stops"] = r.color_stops;
  d["blur_stops"] = r.blur_stops;
  d["edge_pixels"] = r.edge_pixels;
  d["chains"] = r.chains;
  d["chains_kept"] = r.chains_kept;
  d["fit_iterations"] = r.fit_iterations;
  d["psnr"] = r.psnr;  // inf for a render equal to the picture (the CLI's JSON writes "inf")
  d["ssim"] = r.ssim;
  pyb::dict times;
  for (const TraceStageTime& t : r.times) times[pyb::str(t.stage)] = t.ms;
  d["times_ms"] = times;
  d["total_ms"] = r.total_ms;
  d["width"] = r.width;
  d["height"] = r.height;
  d["detail"] = r.detail;
  return d;
}

}  // namespace

void register_trace(pyb::module_& m) {
  m.def(
      "trace",
      [](pyb::object image_or_path, pyb::object max_segments, pyb::object detail, bool blur, int threads,
         pyb::object background, pyb::object progress, bool fit_colours, long long max_pixels) {
        ProgressState st;
        st.callable = progress;
        if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
          throw pyb::type_error(
              "progress: expected a callable(stage: str, done: float) -> bool | None, or None");
        if (max_pixels < 1)
          throw pyb::value_error("max_pixels is " + std::to_string(max_pixels) +
                                 ": expected a positive number of pixels");
        TraceOptions o = options_from(max_segments, detail, blur, threads, background, fit_colours);
        o.cancel = &st.cancel;
        o.progress = trace_progress(st);

        std::string file;  // empty for an array
        Picture picture;
        if (is_path(image_or_path)) {
          file = pyb::module_::import("os").attr("fsdecode")(image_or_path).cast<std::string>();
        } else if (pyb::isinstance<pyb::array>(image_or_path)) {
          picture = picture_from(pyb::reinterpret_borrow<pyb::array>(image_or_path), max_pixels);
        } else {
          throw pyb::type_error(
              "image_or_path: got " +
              pyb::str(pyb::type::handle_of(image_or_path).attr("__name__")).cast<std::string>() +
              "; " + kAccepted);
        }

        Result<TraceResult> r = Error{""};
        Image8 render;
        {
          pyb::gil_scoped_release nogil;
          if (!file.empty()) {
            PictureLimits limits;
            limits.max_pixels = max_pixels;
            Result<Picture> read = read_picture(file, limits);
            if (read)
              picture = std::move(*read);
            else
              r = read.error();
          }
          if (picture.width > 0) {
            r = trace(picture, o);
            // Messages name the file, as `dcshape trace` prints them.
            if (!r && !file.empty() && r.error().message != kTraceCancelled)
              r = Error{file + ": " + r.error().message};
            if (r) render = to_rgb8(r->render);
          }
        }
        if (st.raised) std::rethrow_exception(st.raised);
        if (st.asked_to_cancel || (!r && r.error().message == kTraceCancelled)) {
          pyb::object cancelled = pyb::module_::import("dcshape._dcshape").attr("Cancelled");
          PyErr_SetString(cancelled.ptr(), kTraceCancelled);
          throw pyb::error_already_set();
        }
        TraceResult result = take(std::move(r));
        pyb::dict report = report_dict(result.report);
        report["render"] = rgb8_array(std::move(render));
        return pyb::make_tuple(box_of_document(std::move(result.document)), report);
      },
      pyb::arg("image_or_path"), pyb::arg("max_segments") = pyb::none(), pyb::arg("detail") = pyb::none(),
      pyb::arg("blur") = true, pyb::arg("threads") = 0,
      pyb::arg("background") = pyb::make_tuple(255, 255, 255), pyb::arg("progress") = pyb::none(),
      pyb::arg("fit_colours") = true, pyb::arg("max_pixels") = 16LL * 1024 * 1024,
      "Traces a picture into a diffusion curve image, as `dcshape trace` does: curves on its\n"
      "edges, their blur measured, their colour stops fitted through the renderer.\n"
      "Returns (Document, report).\n"
      "\n"
      "image_or_path: a PNG or JPEG file (str or os.PathLike; read as `dcshape trace` reads\n"
      "it, at most max_pixels width x height), or a numpy array (H, W) grey, (H, W, 3) RGB or\n"
      "(H, W, 4) RGBA (alpha composited over background), rows from the top, dtype uint8\n"
      "(0..255), uint16 (0..65535) or float32/float64 (0..1; values outside clamped, NaN\n"
      "refused); any strides; at least 2 x 2 pixels. The document's canvas is W x H pixels.\n"
      "max_segments: the most cubic segments in all, >= 1; None: as many as detail finds.\n"
      "detail: 0 (strong edges, loose curves) .. 1 (faint edges, tight curves); None: 0.5,\n"
      "or 1 with max_segments. blur: fit each edge's blur (False: sharp curves).\n"
      "fit_colours: colour stops by least squares through the renderer (False: sampled\n"
      "beside the curves). threads: worker threads, 0: all cores (the document depends on\n"
      "the number of threads, as the CLI's does). background: (r, g, b) 0..255 or\n"
      "'#rrggbb', what transparent pixels are composited over.\n"
      "progress: callable(stage, done), stage 'edges', 'chains', 'curves', 'blur', 'colours'\n"
      "(once per colour-fit iteration), 'score', 'done', and done the fraction of the whole,\n"
      "0..1, never decreasing, 1.0 last; called with the GIL, on this thread. Returning\n"
      "False cancels (dcshape.Cancelled is raised); an exception it raises stops the trace\n"
      "and propagates. Either way it is not called again.\n"
      "\n"
      "report: a dict of `dcshape trace --json`'s keys paths, segments, closed_paths,\n"
      "junctions, color_stops, blur_stops, edge_pixels, chains, chains_kept, fit_iterations,\n"
      "psnr (dB, inf for a perfect trace), ssim, times_ms ({stage: ms}), total_ms, width,\n"
      "height, detail (the level used), and 'render': the document's render, an (H, W, 3)\n"
      "uint8 array (what psnr and ssim compare). A picture without edges gives no paths\n"
      "and its mean colour as Document.background. The GIL is released while reading and\n"
      "tracing. Raises dcshape.Error (naming the file) for a file that cannot be read or\n"
      "traced; ValueError or TypeError, saying what is accepted, for bad arguments.");
}

}  // namespace dcshape::py
