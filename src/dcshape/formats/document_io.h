// Reading and writing documents by file name: the entry point the apps use.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// The formats dcshape reads. CurveSetXML, .dvg and .mvg are also written (save_document_as);
/// SceneXML is read only.
enum class FileFormat { kCurveSetXml, kSceneXml, kDvg, kMvg };

/// "CurveSetXML", "SceneXML", "dvg", "mvg": for messages and --json output.
const char* format_name(FileFormat format);

struct LoadedDocument {
  Document document;  ///< with its junction structure (Document::junctions) always set
  FileFormat format = FileFormat::kCurveSetXml;
  std::vector<std::string> warnings;  ///< what was skipped or repaired, one sentence each
  /// True when the junction structure came from the file (dcshape wrote it), false when it was
  /// found from the geometry on load.
  bool junctions_stored = false;
};

/// Reads a file, detecting the format from its content, not its name: a first line "mvg 1.0" is
/// Vitelotte's MVG (formats/mvg.h), a first character '[' harry75369's .dvg (formats/dvg.h), and
/// XML is told by its DOCTYPE (<!DOCTYPE CurveSetXML>, <!DOCTYPE SceneXML>) or, without one, its
/// root element (<curve_set>, <scene>). Messages name `path` as given. Parts of the file that were
/// not read become warnings ("pepper.xml: skipped 3 Poisson curves (not supported)", "neko.mvg:
/// skipped 12376 mesh faces and 6197 vertices ..."); the document is still returned.
Result<LoadedDocument> load_document(const std::string& path, const ReadLimits& limits = {});

/// load_document on bytes already in memory (format detection, warnings and messages alike);
/// `name` stands for the file in messages.
Result<LoadedDocument> parse_document(std::string_view bytes, const std::string& name,
                                      const ReadLimits& limits = {});

/// Writes `doc` atomically in the format its extension names: .dvg and .mvg (case ignored) those
/// formats, an image's name (is_image_name) refused, any other name CurveSetXML (the format
/// that holds everything). On failure the file at
/// `path` is left as it was. Fails without writing if the document could not be read back
/// (canvas not positive, a path without 3m+1 ≥ 4 points, a non-finite number, a colour outside
/// 0..255, a negative blur). What a .dvg or .mvg cannot hold is dropped silently here:
/// save_document_as says what it was.
Status save_document(const Document& doc, const std::string& path);

/// True when `path`'s extension (case ignored) names an image or a video (.png, .svg, .jpg,
/// .jpeg, .apng, .webp, .gif, .mp4, .webm): save_document refuses to write a document there.
bool is_image_name(const std::string& path);

/// The format save_document_as writes to `path`, from its extension (case ignored): .xml
/// CurveSetXML, .dvg, .mvg. An Error naming the path and the extensions otherwise.
Result<FileFormat> format_for_extension(const std::string& path);

/// What save_document_as wrote.
struct SavedDocument {
  FileFormat format = FileFormat::kCurveSetXml;
  /// What the format could not hold, one sentence each ("mvg has no blur: ..."); empty for
  /// CurveSetXML, which holds everything.
  std::vector<std::string> lost;
};

/// Writes `doc` atomically in the format its extension names (format_for_extension), after the
/// checks of save_document: an unknown extension or a document that could not be read back fail
/// without writing, and on any failure the file at `path` is left as it was.
Result<SavedDocument> save_document_as(const Document& doc, const std::string& path);

}  // namespace dcshape
