// Example 04: global deformation — bind four point handles, precompute the deformer, drag one
// handle over 30 frames (one cheap update per frame), write the last frame.
//
//   ./build/release/examples/04_deform data/examples/poivron.xml out.xml
#include <chrono>
#include <cstdio>
#include <memory>

#include "dcshape/deform/deformer.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/rig_presets.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: 04_deform IN.xml OUT.xml\n");
    return 2;
  }
  dcshape::Result<dcshape::LoadedDocument> loaded = dcshape::load_document(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
    return 1;
  }
  const dcshape::Document& doc = loaded->document;
  dcshape::Rig rig = dcshape::grid_handles(doc, 4);  // 2 × 2 handles over the paths
  dcshape::BindOptions options;
  options.mesh.samples_per_segment = 30;  // fewer than the default 100: a quicker bind
  dcshape::Result<dcshape::Binding> binding = dcshape::bind(doc, rig, options);
  if (!binding) {
    std::fprintf(stderr, "%s\n", binding.error().message.c_str());
    return 1;
  }
  auto shared = std::make_shared<const dcshape::Binding>(std::move(*binding));
  dcshape::Result<dcshape::Deformer> deformer = dcshape::Deformer::build(doc, shared);
  if (!deformer) {
    std::fprintf(stderr, "%s\n", deformer.error().message.c_str());
    return 1;
  }
  // Drag handle 0 by 30 px to the right, one pixel per frame, as an editor would.
  std::vector<dcshape::Vec2> points;
  double slowest_ms = 0;
  for (int frame = 1; frame <= 30; ++frame) {
    rig.handles[0].translate = {double(frame), 0.0};
    const auto t0 = std::chrono::steady_clock::now();
    if (dcshape::Status s = deformer->update(dcshape::handle_transforms(rig), points); !s) {
      std::fprintf(stderr, "%s\n", s.error().message.c_str());
      return 1;
    }
    slowest_ms = std::max(slowest_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  dcshape::Document out = doc;
  deformer->apply(points, out);
  const std::vector<dcshape::Affine2> T = dcshape::handle_transforms(rig);
  std::printf("%d control points, 30 updates (slowest %.3f ms), refit error %.3f px (two-sided, dense)\n",
              deformer->point_count(), slowest_ms, deformer->accuracy(out, T).max_refit_error_px);
  if (dcshape::Status s = dcshape::save_document(out, argv[2]); !s) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return 1;
  }
  return 0;
}
