// Authoring ops (formats/ops_json.h: what `dcshape apply` runs) and keyframe animations
// (model/animation.h, formats/animation_json.h, animate/animation_frames.h: what `dcshape
// animate` renders).
//
// Index: apply_ops · Animation (load_animation, parse_animation, pose_at, to_json) ·
// AnimationFrames (document, render).
//
// AnimationFrames.document and .render run without the GIL.
#include <memory>

#include "common.h"
#include "dcshape/animate/animation_frames.h"
#include "dcshape/formats/animation_json.h"
#include "dcshape/formats/ops_json.h"
#include "dcshape/model/animation.h"

namespace dcshape::py {

namespace {

/// A Python AnimationFrames (which keeps its own copies of the rest document and binding).
struct PyAnimationFrames {
  std::unique_ptr<AnimationFrames> frames;
  Image frame;  ///< what render() renders into, kept across frames (as `dcshape animate` does)
};

// `ops` as the text of an ops file: a str is the text itself; anything else (a list of op
// dicts, or the whole {"version": 1, "ops": [...]} object) goes through json.dumps.
std::string ops_text(const pyb::handle& ops) {
  if (pyb::isinstance<pyb::str>(ops)) return ops.cast<std::string>();
  pyb::object dumps = pyb::module_::import("json").attr("dumps");
  if (pyb::isinstance<pyb::list>(ops) || pyb::isinstance<pyb::tuple>(ops)) {
    pyb::dict whole;
    whole["version"] = 1;
    whole["ops"] = ops;
    return dumps(whole).cast<std::string>();
  }
  return dumps(ops).cast<std::string>();
}

pyb::object to_python(const nlohmann::json& j) {
  return pyb::module_::import("json").attr("loads")(j.dump());
}

}  // namespace

void register_animate(pyb::module_& m) {
  m.def(
      "apply_ops",
      [](DocumentBox& doc, pyb::object ops, const std::string& name) {
        Result<std::vector<AuthoringOp>> parsed = parse_ops(ops_text(ops), name);
        if (!parsed) raise(parsed.error());
        // Ops add and delete paths and stops: storage a view points into could be freed.
        refuse_with_live_views(doc, "apply authoring ops");
        Result<nlohmann::json> results = apply_ops(doc.doc, *parsed, name);
        if (!results) raise(results.error());
        ++doc.structure;  // paths may have come or gone (the ops keep the junctions)
        return to_python(*results);
      },
      pyb::arg("doc"), pyb::arg("ops"), pyb::arg("name") = "<ops>",
      "Runs authoring ops on doc in place, as `dcshape apply` does (formats/ops_json.h; the ops\n"
      "file format is docs/reference.md's): ops is the file's text (str), its object\n"
      "({'version': 1, 'ops': [...]}) or the list of ops ([{'op': 'add_path', ...}, ...]).\n"
      "Returns one dict per op ({'op', 'path'} and what it made: 'index', 'fit_error_px').\n"
      "Raises dcshape.Error naming `name` and the op, with doc unchanged; BufferError while\n"
      "numpy views of doc's points or stops are alive.");

  pyb::class_<Animation>(
      m, "Animation",
      "A keyframe animation of a rig (model/animation.h): keys of the handles' and cage\n"
      "vertices' poses at times in seconds, interpolated between (smooth, linear or step).")
      .def_readonly("fps", &Animation::fps, "Frames per second, > 0.")
      .def_readonly("duration", &Animation::duration, "Seconds; 0: the last key's time.")
      .def_property_readonly("length", &Animation::length, "The length played, seconds.")
      .def_property_readonly(
          "frame_count", [](const Animation& a) { return frame_count(a); },
          "Frames played: frame k is at time k / fps.")
      .def_property_readonly(
          "key_times",
          [](const Animation& a) {
            std::vector<double> t;
            for (const Keyframe& k : a.keys) t.push_back(k.time);
            return t;
          },
          "The keys' times, seconds, increasing.")
      .def_readonly("document", &Animation::document,
                    "The document animated, as written in the file (relative to it).")
      .def_property_readonly(
          "rig", [](const Animation& a) { return a.rig; },
          "A copy of the rig at rest (the keys give its transforms).")
      .def(
          "pose_at", [](const Animation& a, double t) { return pose_at(a, t); }, pyb::arg("t"),
          "The rig posed at time t (seconds; clamped to the keys): a copy.")
      .def(
          "to_json", [](const Animation& a) { return write_animation(a); },
          "The animation file's text (unknown fields kept).")
      .def("__repr__", [](const Animation& a) {
        return "<dcshape.Animation " + std::to_string(a.keys.size()) + " keys, " +
               std::to_string(frame_count(a)) + " frames at " + std::to_string(a.fps) + " fps>";
      });
  m.def(
      "load_animation",
      [](const std::string& path) {
        Result<Animation> a;
        {
          pyb::gil_scoped_release nogil;
          a = read_animation(path);
        }
        return take(std::move(a));
      },
      pyb::arg("path"),
      "Reads an animation file (docs/reference.md: version 1, the rig inline or by file).\n"
      "Raises dcshape.Error naming the file and the field.");
  m.def(
      "parse_animation",
      [](const std::string& text, const std::string& name, const std::string& folder) {
        return take(parse_animation(text, name, folder));
      },
      pyb::arg("text"), pyb::arg("name") = "<animation>", pyb::arg("folder") = ".",
      "load_animation on text; `folder` is where a rig file it names is looked for.");

  pyb::class_<PyAnimationFrames>(
      m, "AnimationFrames",
      "The frames of an animation of a document: each frame's document (the rest document\n"
      "deformed by the pose at k / fps) and its render, warm from the frame before (a cold\n"
      "render every 24 frames), as `dcshape animate` renders them.")
      .def(pyb::init([](const DocumentBox& rest, const Animation& anim, const PyBinding& binding,
                        int threads) {
             Result<AnimationFrames> f = [&] {
               pyb::gil_scoped_release nogil;
               return AnimationFrames::make(rest.doc, anim, binding.binding, {}, threads);
             }();
             auto out = std::make_unique<PyAnimationFrames>();
             out->frames = std::make_unique<AnimationFrames>(take(std::move(f)));
             return out;
           }),
           pyb::arg("rest"), pyb::arg("animation"), pyb::arg("binding"), pyb::kw_only(),
           pyb::arg("threads") = 0,
           "rest: the document animated; binding: bind(rest, animation.rig). threads <= 0: all.\n"
           "Raises dcshape.Error (a binding of another document or rig, an animation without "
           "keys).")
      .def_property_readonly(
          "frame_count", [](const PyAnimationFrames& f) { return f.frames->frame_count(); },
          "Frames 0 .. frame_count - 1.")
      .def(
          "document",
          [](const PyAnimationFrames& f, int frame) {
            Document out;
            Status s;
            {
              pyb::gil_scoped_release nogil;
              s = f.frames->document(frame, out);
            }
            check(s);
            return box_of_document(std::move(out));
          },
          pyb::arg("frame"),
          "Frame `frame`'s document (a new Document): what `dcshape animate --xml` writes.")
      .def(
          "render",
          [](PyAnimationFrames& f, int frame, int width, int height, double scale, bool blur) {
            RenderOptions ro;
            ro.width = width;
            ro.height = height;
            ro.scale = scale;
            ro.blur = blur;
            auto copy = std::make_shared<Image>();
            Status s;
            {
              pyb::gil_scoped_release nogil;
              s = f.frames->render(frame, ro, f.frame);
              if (s) *copy = f.frame;  // the array owns a copy: f.frame stays the renderer's
            }
            check(s);
            return image_view(copy, false);
          },
          pyb::arg("frame"), pyb::kw_only(), pyb::arg("width") = 0, pyb::arg("height") = 0,
          pyb::arg("scale") = 1.0, pyb::arg("blur") = true,
          "Frame `frame` rendered to an (H, W, 3) float32 array in [0, 1], as `dcshape animate`\n"
          "renders it (warm from the frame before when that was the last rendered; use the same\n"
          "size for every frame of a run). The array owns its pixels.");
}

}  // namespace dcshape::py
