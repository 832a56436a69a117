// libFuzzer target: the .dvg reader (parse_dvg), and load_document's detection in front of it
// (parse_document). Whatever the bytes, reading returns a document or an error that names the
// file; a document that was read is queried as dcshape info does (fuzz_check.h), written as .dvg
// and read back to the same document (foreign_check.h), and saved as CurveSetXML and read back.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dcshape/formats/document_io.h"
#include "dcshape/formats/dvg.h"
#include "foreign_check.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dcshape;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const ReadLimits limits = fuzz::fuzz_limits();

  const Result<ForeignDocument> doc = parse_dvg(text, "fuzz.dvg", limits);
  if (!doc) {
    fuzz::check_message(doc.error(), "fuzz.dvg");
  } else {
    for (const std::string& w : doc->warnings) {
      DCSHAPE_FUZZ_CHECK(w.rfind("fuzz.dvg:", 0) == 0, w);
    }
    fuzz::exercise(doc->document);
    const ForeignText written = write_dvg(doc->document);
    const Result<ForeignDocument> again = parse_dvg(written.text, "written.dvg");
    DCSHAPE_FUZZ_CHECK(again.ok(),
                       again.ok() ? std::string() : again.error().message + "\n" + written.text);
    fuzz::check_near_document(doc->document, again->document);
    // Written a second time, the text is the same (the writer is a fixed point after one pass
    // for .mvg; .dvg's 15 digits may move the last digit once, so only the document is compared).
    const Result<ForeignDocument> third = parse_dvg(write_dvg(again->document).text, "written.dvg");
    DCSHAPE_FUZZ_CHECK(third.ok(), third.ok() ? std::string() : third.error().message);
    fuzz::check_near_document(again->document, third->document);
    fuzz::check_round_trip(doc->document);  // as CurveSetXML
  }

  // The apps' entry point: a file it takes for .dvg is what parse_dvg reads.
  const Result<LoadedDocument> loaded = parse_document(text, "fuzz.dvg", limits);
  if (!loaded) {
    fuzz::check_message(loaded.error(), "fuzz.dvg");
  } else if (loaded->format == FileFormat::kDvg) {
    DCSHAPE_FUZZ_CHECK(doc.ok(), "parse_document read what parse_dvg refused");
    fuzz::check_loaded(*loaded, doc->document);
  }
  return 0;
}
