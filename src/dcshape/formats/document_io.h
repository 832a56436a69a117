// Reading and writing documents by file name: the entry point the apps use.
#pragma once

#include <string>
#include <vector>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

enum class FileFormat { kCurveSetXml, kSceneXml };

struct LoadedDocument {
  Document document;
  FileFormat format = FileFormat::kCurveSetXml;
  std::vector<std::string> warnings;  ///< what was skipped or repaired, one sentence each
};

/// Reads a file, detecting the format from its DOCTYPE / root element.
Result<LoadedDocument> load_document(const std::string& path, const ReadLimits& limits = {});

/// Writes CurveSetXML atomically (the only format written so far).
Status save_document(const Document& doc, const std::string& path);

}  // namespace dcshape
