// Example 01: read a diffusion curve image and print what it holds.
//
//   ./build/release/examples/01_info data/examples/poivron.xml
#include <cstdio>

#include "dcshape/formats/document_io.h"
#include "dcshape/model/junctions.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: 01_info FILE.xml\n");
    return 2;
  }
  dcshape::Result<dcshape::LoadedDocument> loaded = dcshape::load_document(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
    return 1;
  }
  const dcshape::Document& doc = loaded->document;
  const dcshape::Topology topo = dcshape::find_topology(doc);
  std::printf("%d x %d canvas, %zu paths, %d segments, %zu junctions (%d smooth)\n", doc.width,
              doc.height, doc.paths.size(), doc.segment_count(), topo.junctions.size(),
              topo.smooth_junction_count());
  // The first path's colours along its length (u in segments).
  const dcshape::Path& p = doc.paths.front();
  for (double u = 0; u <= p.segment_count(); u += 1.0) {
    const dcshape::Rgb l = p.left_color(u), r = p.right_color(u);
    const dcshape::Vec2 at = p.eval(u);
    std::printf("u=%.0f at (%.1f, %.1f): left (%.0f, %.0f, %.0f) right (%.0f, %.0f, %.0f)\n", u, at.x,
                at.y, l.r, l.g, l.b, r.r, r.g, r.b);
  }
  return 0;
}
