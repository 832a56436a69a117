// Example 03: local editing — grab the curve nearest a click, drag it (many moves, one undo step),
// then undo and check that the document is back bit for bit.
//
//   ./build/release/examples/03_local_edit data/examples/poivron.xml
#include <cstdio>

#include "dcshape/edit/history.h"
#include "dcshape/edit/local_edit.h"
#include "dcshape/formats/document_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: 03_local_edit FILE.xml\n");
    return 2;
  }
  dcshape::Result<dcshape::LoadedDocument> loaded = dcshape::load_document(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
    return 1;
  }
  dcshape::Document doc = loaded->document;
  const dcshape::Document original = doc;
  dcshape::History history;
  dcshape::LocalEditor editor(doc, history, {});  // follow mode, 8 px pick radius

  // Click on the first path's curve at u = 0.5 and drag 12 px to the right in 4 moves.
  const dcshape::Vec2 click = doc.paths.front().eval(0.5);
  const dcshape::Pick pick = editor.begin_drag(click);
  if (!pick.found()) {
    std::fprintf(stderr, "nothing to grab at (%.1f, %.1f)\n", click.x, click.y);
    return 1;
  }
  for (int k = 1; k <= 4; ++k) editor.move_drag(click + dcshape::Vec2{3.0 * k, 0.0});
  editor.end_drag();
  std::printf("picked path %d, segment %d at t = %.3f; the curve point is now at (%.3f, %.3f)\n",
              pick.path, pick.segment, pick.t,
              doc.paths[std::size_t(pick.path)].segment(pick.segment).eval(pick.t).x,
              doc.paths[std::size_t(pick.path)].segment(pick.segment).eval(pick.t).y);
  std::printf("history: %zu step(s)\n", history.undo_count());
  editor.undo();
  std::printf("after undo the document is %s\n", doc == original ? "restored exactly" : "NOT restored");
  return doc == original ? 0 : 1;
}
