// libFuzzer target: the SceneXML reader (parse_scene_xml). Whatever the bytes, reading returns a
// document or an error that names the file; a document that was read is queried as dcshape info
// does and converted to CurveSetXML and read back unchanged, as dcshape convert does.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dcshape/formats/document_io.h"
#include "dcshape/formats/scene_xml.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dcshape;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const ReadLimits limits = fuzz::fuzz_limits();

  const Result<SceneDocument> scene = parse_scene_xml(text, "fuzz.xml", limits);
  if (!scene) {
    fuzz::check_message(scene.error(), "fuzz.xml");
  } else {
    for (const std::string& s : scene->report.skipped) {
      DCSHAPE_FUZZ_CHECK(s.rfind("skipped ", 0) == 0, s);
    }
    fuzz::exercise(scene->document);
    fuzz::check_round_trip(scene->document);
  }

  const Result<LoadedDocument> loaded = parse_document(text, "fuzz.xml", limits);
  if (!loaded) {
    fuzz::check_message(loaded.error(), "fuzz.xml");
  } else if (loaded->format == FileFormat::kSceneXml) {
    DCSHAPE_FUZZ_CHECK(scene.ok() && loaded->warnings.size() == scene->report.skipped.size(),
                       "parse_document and parse_scene_xml disagree");
    fuzz::check_loaded(*loaded, scene->document);
  }
  return 0;
}
