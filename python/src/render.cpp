// Rendering (render/renderer.h) and PNG files (render/image.h).
//
// Index: options from keywords · image arrays · Renderer (warm frames) · render · PNG.
//
// Images are (H, W, 3) float32 arrays of R, G, B in [0, 1], row-major from the top-left pixel:
// the library's Image as it is. Both dcshape.render() and Renderer.render() hand the image's own
// buffer to numpy (no copy): the array owns it, and nothing else writes it (PyRenderer below).
#include <algorithm>
#include <chrono>
#include <cstring>
#include <mutex>

#include "common.h"
#include "dcshape/render/renderer.h"

namespace dcshape::py {

namespace {

RenderOptions options_from(int width, int height, double scale, bool blur, bool antialias,
                           bool warm_start, const pyb::object& window) {
  RenderOptions ro;
  ro.width = width;
  ro.height = height;
  ro.scale = scale;
  ro.blur = blur;
  ro.antialias = antialias;
  ro.warm_start = warm_start;
  if (!window.is_none()) {
    auto w = window.cast<std::vector<int>>();
    if (w.size() != 4)
      throw pyb::value_error("window: expected (x, y, width, height) in output pixels");
    ro.window = {w[0], w[1], w[2], w[3]};
  }
  return ro;
}


// An (H, W, 3 or 4) float array as an Image (a copy).
Image image_from(const pyb::handle& obj) {
  auto a = pyb::array_t<float, pyb::array::c_style | pyb::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4))
    throw pyb::value_error("image: expected an (H, W, 3) or (H, W, 4) array");
  Image img;
  img.height = int(a.shape(0));
  img.width = int(a.shape(1));
  img.channels = int(a.shape(2));
  img.data.assign(a.data(), a.data() + a.size());
  return img;
}

Image8 image8_from(const pyb::handle& obj) {
  pyb::array a = pyb::array::ensure(obj);
  if (!a) throw pyb::value_error("image: expected an array");
  if (a.dtype().kind() == 'u' && a.itemsize() == 1) {
    auto u = pyb::array_t<std::uint8_t, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
    if (u.ndim() != 3 || (u.shape(2) != 3 && u.shape(2) != 4))
      throw pyb::value_error("image: expected an (H, W, 3) or (H, W, 4) uint8 array");
    Image8 img;
    img.height = int(u.shape(0));
    img.width = int(u.shape(1));
    img.channels = int(u.shape(2));
    img.data.assign(u.data(), u.data() + u.size());
    return img;
  }
  Image f = image_from(a);
  Image8 img = to_rgb8(f);
  return img;
}

pyb::dict stats_dict(const RenderStats& s) {
  pyb::dict d;
  d["width"] = s.width;
  d["height"] = s.height;
  d["iterations"] = s.solve.iterations;
  d["levels"] = s.solve.levels;
  d["converged"] = s.solve.converged;
  d["warm"] = s.warm;
  d["crossings"] = s.crossings;
  d["raster_ms"] = s.raster_ms;
  d["setup_ms"] = s.setup_ms;
  d["solve_ms"] = s.solve_ms;
  d["finish_ms"] = s.finish_ms;
  d["total_ms"] = s.total_ms;
  return d;
}

}  // namespace

pyb::array_t<std::uint8_t> rgb8_array(Image8&& img) {
  auto* owner = new Image8(std::move(img));
  pyb::capsule base(owner, [](void* p) { delete static_cast<Image8*>(p); });
  const std::size_t c = std::size_t(owner->channels), w = std::size_t(owner->width);
  return pyb::array_t<std::uint8_t>({std::size_t(owner->height), w, c}, {w * c, c, std::size_t(1)},
                                    owner->data.data(), base);
}

// (H, W, C) float32 over an image kept alive by `owner`.
pyb::array_t<float> image_view(const std::shared_ptr<Image>& owner, bool readonly) {
  Image& img = *owner;
  auto* keep = new std::shared_ptr<Image>(owner);
  pyb::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<Image>*>(p); });
  const std::size_t c = std::size_t(img.channels), w = std::size_t(img.width);
  pyb::array_t<float> a({std::size_t(img.height), w, c},
                        {w * c * sizeof(float), c * sizeof(float), sizeof(float)}, img.data.data(),
                        base);
  if (readonly)
    pyb::detail::array_proxy(a.ptr())->flags &= ~pyb::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// The Python Renderer: a C++ Renderer, the frame it renders into, and the pixel buffers of
/// frames Python has dropped.
///
/// Each frame's pixels leave the renderer without a copy: after render_into, the frame's buffer
/// is moved into the array returned (which then owns it; the renderer never writes it again),
/// and the frame gets a buffer of a dropped array back, so that a loop that keeps one frame at a
/// time neither copies nor allocates. (A view of the renderer's own frame would not do: the blur
/// swaps the frame's storage with its scratch image every frame.)
struct PyRenderer {
  struct FreeBuffers {
    std::vector<std::vector<float>> buffers;  // at most kKeep, any size
  };
  static constexpr std::size_t kKeep = 2;
  std::unique_ptr<Renderer> renderer;
  Image frame;
  std::shared_ptr<FreeBuffers> free = std::make_shared<FreeBuffers>();

  explicit PyRenderer(int threads) : renderer(std::make_unique<Renderer>(threads)) {}

  /// Held by a render from Python from before its frame is prepared until the pixels are taken:
  /// two Python threads rendering with one Renderer take turns. Waited for without the GIL.
  std::mutex busy;

  /// The lock on `busy`, waited for with the GIL released (a thread holding it may need the GIL
  /// to finish).
  std::unique_lock<std::mutex> lock() {
    pyb::gil_scoped_release nogil;
    return std::unique_lock<std::mutex>(busy);
  }

  // Gives `frame` a buffer of the output's size from the free list, or none (render_into then
  // allocates one). With the GIL held: the free list is also touched by frames' capsules.
  void prepare(const Document& doc, const RenderOptions& ro) {
    int w = ro.window.width, h = ro.window.height;
    if (ro.window.empty()) {
      const Result<std::pair<int, int>> size = output_size(doc, ro);
      if (!size) raise(size.error());
      w = size->first;
      h = size->second;
    }
    const std::size_t n = std::size_t(w) * std::size_t(h) * 3;
    if (frame.data.size() != n) {
      frame = Image();
      for (auto& b : free->buffers)
        if (b.size() == n) {
          frame.data.swap(b);
          frame.width = w;
          frame.height = h;
          frame.channels = 3;
          break;
        }
    }
  }

  // Renders into `frame`, without the GIL (after prepare, under `busy`).
  Status render_prepared(const Document& doc, const RenderOptions& ro) { return renderer->render_into(doc, ro, frame); }

  // The frame's pixels as an (H, W, 3) array that owns them; the frame is left without a buffer
  // (width 0, so that render_into cannot write into an empty one).
  pyb::array_t<float> take_frame() {
    auto* owned = new std::vector<float>();
    owned->swap(frame.data);
    const std::size_t w = std::size_t(frame.width), h = std::size_t(frame.height);
    frame = Image();
    // The capsule runs with the GIL held, which also guards `free`.
    struct Owner {
      std::vector<float>* data;
      std::weak_ptr<FreeBuffers> free;
    };
    auto* owner = new Owner{owned, free};
    pyb::capsule base(owner, [](void* p) {
      auto* o = static_cast<Owner*>(p);
      if (auto f = o->free.lock(); f && f->buffers.size() < kKeep)
        f->buffers.push_back(std::move(*o->data));
      else if (f)
        f->buffers.front() = std::move(*o->data);
      delete o->data;
      delete o;
    });
    return pyb::array_t<float>({h, w, std::size_t(3)},
                               {w * 3 * sizeof(float), 3 * sizeof(float), sizeof(float)},
                               owned->data(), base);
  }
};

// Median of the seconds each call took.
double median_seconds(std::vector<double> t) {
  if (t.empty()) return 0;
  std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(t.size() / 2), t.end());
  return t[t.size() / 2];
}

void register_render(pyb::module_& m) {
  pyb::module_ bench = m.attr("_bench");
  bench.def(
      "render_warm",
      [](PyRenderer& r, std::vector<std::shared_ptr<DocumentBox>> docs, int n, int width,
         int height) {
        if (docs.empty() || n < 1)
          throw pyb::value_error("render_warm: give at least one document and n >= 1");
        RenderOptions ro = options_from(width, height, 1.0, true, true, true, pyb::none());
        std::vector<double> times;
        auto busy = r.lock();
        r.prepare(docs.front()->doc, ro);  // the frame keeps its buffer through the loop
        Status st;
        {
          pyb::gil_scoped_release nogil;
          for (int i = 0; i < n && st; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            st = r.render_prepared(docs[std::size_t(i) % docs.size()]->doc, ro);
            times.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          }
        }
        check(st);
        return median_seconds(times);
      },
      pyb::arg("renderer"), pyb::arg("docs"), pyb::arg("n"), pyb::arg("width") = 0,
      pyb::arg("height") = 0,
      "The C++ baseline of Renderer.render(docs[i % len(docs)]): n warm renders in a C++ loop "
      "(into\n"
      "the renderer's frame, as Renderer.render renders before handing the pixels over); the "
      "median\n"
      "seconds of one.");
  pyb::class_<PyRenderer>(
      m, "Renderer",
      "Renders documents, keeping its buffers, multigrid hierarchy and last solution between\n"
      "frames: rendering again after a small change of shape starts from the last frame and\n"
      "stops at warm_tolerance (1/255); stats()['warm'] says it did. A new size, or\n"
      "reset_warm_start(), makes the next render cold (0.5/255).")
      .def(pyb::init<int>(), pyb::arg("threads") = 0, "threads <= 0: all hardware threads.")
      .def(
          "render",
          [](PyRenderer& r, const DocumentBox& doc, int width, int height, double scale, bool blur,
             bool antialias, bool warm_start, pyb::object window) {
            const RenderOptions ro =
                options_from(width, height, scale, blur, antialias, warm_start, window);
            auto busy = r.lock();
            r.prepare(doc.doc, ro);
            Status s;
            {
              pyb::gil_scoped_release nogil;
              s = r.render_prepared(doc.doc, ro);
            }
            check(s);
            return r.take_frame();
          },
          pyb::arg("doc"), pyb::kw_only(), pyb::arg("width") = 0, pyb::arg("height") = 0,
          pyb::arg("scale") = 1.0, pyb::arg("blur") = true, pyb::arg("antialias") = true,
          pyb::arg("warm_start") = true, pyb::arg("window") = pyb::none(),
          "Renders `doc` to an (H, W, 3) float32 array, R, G, B in [0, 1].\n\n"
          "width, height: output pixels (0: canvas x scale; one given: the other keeps the "
          "aspect).\n"
          "scale: output size as a multiple of the canvas where width/height are 0.\n"
          "blur: apply the blur stops. antialias: coverage-weighted curve edges.\n"
          "warm_start: start from the previous frame when the size is unchanged.\n"
          "window: (x, y, w, h) output pixels of the whole image to render (the result is h x w).\n"
          "The array owns the frame's pixels (no copy; the renderer never writes them again); the\n"
          "buffer of a dropped frame is reused for a later one. The GIL is released while "
          "rendering.")
      .def(
          "stats",
          [](PyRenderer& r) {
            auto busy = r.lock();
            return stats_dict(r.renderer->stats());
          },
          "Of the last render: width, height, iterations, levels, converged, warm, crossings and\n"
          "raster_ms, setup_ms, solve_ms, finish_ms, total_ms (milliseconds).")
      .def(
          "reset_warm_start",
          [](PyRenderer& r) {
            auto busy = r.lock();
            r.renderer->reset_warm_start();
          },
          "Forget the previous frame: the next render starts cold.")
      .def_property_readonly(
          "threads", [](PyRenderer& r) { return r.renderer->pool().size(); },
          "Threads the renderer uses (the caller's included).");

  m.def(
      "render",
      [](const DocumentBox& doc, int width, int height, bool blur, double scale, bool antialias,
         int threads) {
        RenderOptions ro = options_from(width, height, scale, blur, antialias, true, pyb::none());
        ro.keep_work_memory = false;  // one image, as `dcshape render` renders it
        auto img = std::make_shared<Image>();
        {
          pyb::gil_scoped_release nogil;
          Renderer renderer(threads);
          *img = take(renderer.render(doc.doc, ro));
        }
        return image_view(img, false);
      },
      pyb::arg("doc"), pyb::arg("width") = 0, pyb::arg("height") = 0, pyb::arg("blur") = true,
      pyb::kw_only(), pyb::arg("scale") = 1.0, pyb::arg("antialias") = true,
      pyb::arg("threads") = 0,
      "Renders `doc` once, cold, as `dcshape render` does: an (H, W, 3) float32 array of R, G, B "
      "in\n"
      "[0, 1] (H = height rows, W = width columns; 0: canvas x scale, one given: the other keeps "
      "the\n"
      "aspect). to_rgb8 of it is the CLI's PNG pixel for pixel. The array owns the image (no "
      "copy).\n"
      "Raises dcshape.Error for a document that cannot be rendered or an image over 64 Mpx.");

  m.def(
      "to_rgb8",
      [](pyb::object image) {
        Image img = image_from(image);
        Image8 out;
        {
          pyb::gil_scoped_release nogil;
          out = to_rgb8(img);
        }
        return rgb8_array(std::move(out));
      },
      pyb::arg("image"),
      "An (H, W, 3 or 4) float image (values clamped to [0, 1]) rounded to (H, W, 3) uint8, as "
      "the\n"
      "PNG writer rounds it.");
  m.def(
      "write_png",
      [](const std::string& path, pyb::object image) {
        Image8 img = image8_from(image);
        pyb::gil_scoped_release nogil;
        ThreadPool pool(0);
        check(write_png(img, path, &pool));
      },
      pyb::arg("path"), pyb::arg("image"),
      "Writes an (H, W, 3|4) image as PNG, atomically: uint8 as it is, floats in [0, 1] rounded "
      "as\n"
      "to_rgb8 does (so write_png(p, render(doc)) writes `dcshape render`'s file). Raises "
      "dcshape.Error.");
  m.def(
      "read_png",
      [](const std::string& path) {
        Result<Image8> r;
        {
          pyb::gil_scoped_release nogil;
          r = read_png(path);
        }
        return rgb8_array(take(std::move(r)));
      },
      pyb::arg("path"),
      "Reads a PNG as (H, W, 3) uint8 RGB (alpha, palette, grey, 16-bit converted).");
}

}  // namespace dcshape::py
