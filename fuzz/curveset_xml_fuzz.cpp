// libFuzzer target: the CurveSetXML reader (parse_curveset_xml), and load_document's format
// detection in front of it (parse_document). Whatever the bytes, reading returns a document or
// an error that names the file; a document that was read is queried as dcshape info does and
// saved and read back unchanged (fuzz_check.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/document_io.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dcshape;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const ReadLimits limits = fuzz::fuzz_limits();

  const Result<Document> doc = parse_curveset_xml(text, "fuzz.xml", limits);
  if (!doc) {
    fuzz::check_message(doc.error(), "fuzz.xml");
  } else {
    fuzz::exercise(*doc);
    fuzz::check_round_trip(*doc);
  }

  // The apps' entry point: the same reader behind a look at the DOCTYPE or root element.
  const Result<LoadedDocument> loaded = parse_document(text, "fuzz.xml", limits);
  if (!loaded) {
    fuzz::check_message(loaded.error(), "fuzz.xml");
  } else if (loaded->format == FileFormat::kCurveSetXml) {
    DCSHAPE_FUZZ_CHECK(doc.ok(), "parse_document read what parse_curveset_xml refused");
    fuzz::check_loaded(*loaded, *doc);
  }
  return 0;
}
