// Reading and writing documents by file name: the entry point the apps use.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

enum class FileFormat { kCurveSetXml, kSceneXml };

struct LoadedDocument {
  Document document;  ///< with its junction structure (Document::junctions) always set
  FileFormat format = FileFormat::kCurveSetXml;
  std::vector<std::string> warnings;  ///< what was skipped or repaired, one sentence each
  /// True when the junction structure came from the file (dcshape wrote it), false when it was
  /// found from the geometry on load.
  bool junctions_stored = false;
};

/// Reads a file, detecting the format from its DOCTYPE (<!DOCTYPE CurveSetXML>,
/// <!DOCTYPE SceneXML>) or, without one, its root element (<curve_set>, <scene>). Messages name
/// `path` as given. Parts of the file that were not read become warnings ("pepper.xml: skipped
/// 3 Poisson curves (not supported)"); the document is still returned.
Result<LoadedDocument> load_document(const std::string& path, const ReadLimits& limits = {});

/// load_document on bytes already in memory (format detection, warnings and messages alike);
/// `name` stands for the file in messages.
Result<LoadedDocument> parse_document(std::string_view bytes, const std::string& name,
                                      const ReadLimits& limits = {});

/// Writes CurveSetXML atomically (the only format written so far): on failure the file at
/// `path` is left as it was. Fails without writing if the document could not be read back
/// (canvas not positive, a path without 3m+1 ≥ 4 points, a non-finite number, a colour outside
/// 0..255, a negative blur).
Status save_document(const Document& doc, const std::string& path);

}  // namespace dcshape
