// libFuzzer target: the authoring batch reader (parse_ops) and apply_ops. Whatever the bytes,
// reading returns ops or an error that names the file; ops that were read are applied to a small
// document with junctions: an error names the file and leaves the document as it was, a success
// leaves a junction structure true to the geometry and a document that saves and reads back.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/ops_json.h"
#include "dcshape/model/junctions.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dcshape;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Result<std::vector<AuthoringOp>> ops = parse_ops(text, "fuzz.json");
  if (!ops) {
    fuzz::check_message(ops.error(), "fuzz.json");
    return 0;
  }
  if (ops->size() > 64) return 0;  // bounded work per input (each op may copy the document)
  Document doc;
  doc.width = doc.height = 100;
  Path a;
  a.points = {{10, 10}, {20, 0}, {40, 0}, {50, 10}, {60, 20}, {70, 40}, {60, 60}};
  a.left = {{0.0, {10, 20, 30}}, {1.5, {200, 0, 0}}};
  a.right = {{0.0, {1, 2, 3}}};
  a.blur = {{1.0, 2.0}};
  Path b;
  b.points = {{60, 60}, {50, 70}, {40, 80}, {30, 90}};
  b.left = b.right = {{0.0, {9, 9, 9}}};
  doc.paths = {a, b};
  doc.junctions = structure_of(find_topology(doc));
  const Document before = doc;
  const Result<nlohmann::json> report = apply_ops(doc, *ops, "fuzz.json");
  if (!report) {
    fuzz::check_message(report.error(), "fuzz.json");
    DCSHAPE_FUZZ_CHECK(doc == before, "a failed batch changed the document");
    return 0;
  }
  DCSHAPE_FUZZ_CHECK(report->size() == ops->size(), "not one report per op");
  const Status valid = check_structure(doc, *doc.junctions, 1e-6);
  DCSHAPE_FUZZ_CHECK(valid.ok(), valid.ok() ? std::string() : valid.error().message);
  const std::string xml = write_curveset_xml(doc);
  const Result<Document> again = parse_curveset_xml(xml, "written.xml");
  DCSHAPE_FUZZ_CHECK(again.ok(), again.ok() ? std::string() : again.error().message);
  return 0;
}
