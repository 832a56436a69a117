// Example 02: render a diffusion curve image, then move every curve and render again from the
// previous frame (what an editor does while the user drags).
//
//   ./build/release/examples/02_render data/examples/poivron.xml out.png
#include <cstdio>

#include "dcshape/formats/document_io.h"
#include "dcshape/render/renderer.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: 02_render IN.xml OUT.png\n");
    return 2;
  }
  dcshape::Result<dcshape::LoadedDocument> loaded = dcshape::load_document(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
    return 1;
  }
  dcshape::Document doc = loaded->document;
  dcshape::Renderer renderer;  // keeps its buffers and the last solution
  dcshape::RenderOptions options;
  dcshape::Result<dcshape::Image> first = renderer.render(doc, options);
  if (!first) {
    std::fprintf(stderr, "%s\n", first.error().message.c_str());
    return 1;
  }
  std::printf("cold: %d iterations, %.1f ms\n", renderer.stats().solve.iterations, renderer.stats().total_ms);

  for (dcshape::Path& path : doc.paths)
    for (dcshape::Vec2& p : path.points) p += dcshape::Vec2{1.5, 0.5};  // a small drag
  dcshape::Result<dcshape::Image> second = renderer.render(doc, options);
  if (!second) {
    std::fprintf(stderr, "%s\n", second.error().message.c_str());
    return 1;
  }
  std::printf("warm: %d iterations, %.1f ms\n", renderer.stats().solve.iterations, renderer.stats().total_ms);
  if (dcshape::Status s = dcshape::write_png(dcshape::to_rgb8(*second), argv[2]); !s) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return 1;
  }
  return 0;
}
