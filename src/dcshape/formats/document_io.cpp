// Loading and saving documents by file name: format detection, warnings, atomic saving.
//
// Index: format sniffing · load_document / parse_document · check_writable · save_document ·
// save_document_as.
#include "dcshape/formats/document_io.h"

#include <cmath>
#include <string>
#include <string_view>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/dvg.h"
#include "dcshape/formats/junction_attributes.h"
#include "dcshape/formats/mvg.h"
#include "dcshape/formats/scene_xml.h"
#include "dcshape/model/junctions.h"

namespace dcshape {

namespace {

// What the start of a file says it is: the DOCTYPE name, or failing that the root element's name.
struct Declared {
  std::string doctype;
  std::string root;
  bool blank = false;  ///< nothing but whitespace (and a byte order mark)
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_name_char(char c) {
  return c != '>' && c != '/' && c != '[' && c != '<' && !is_space(c) && c != '\0';
}

// A cheap look at the prolog, so that a file is parsed once, by the reader of its format.
// Skips the XML declaration, processing instructions and comments.
Declared sniff(std::string_view text) {
  Declared out;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t i = 0;
  auto name_at = [&](std::size_t from) {
    while (from < text.size() && is_space(text[from])) ++from;
    std::size_t end = from;
    while (end < text.size() && is_name_char(text[end])) ++end;
    return std::string(text.substr(from, end - from));
  };
  for (;;) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i == text.size()) {
      out.blank = out.doctype.empty() && out.root.empty();
      return out;
    }
    const std::string_view rest = text.substr(i);
    if (rest.substr(0, 2) == "<?" || rest.substr(0, 4) == "<!--") {
      const std::string_view close = rest[1] == '?' ? "?>" : "-->";
      const std::size_t end = rest.find(close);
      if (end == std::string_view::npos) return out;
      i += end + close.size();
    } else if (rest.substr(0, 9) == "<!DOCTYPE") {
      out.doctype = name_at(i + 9);
      return out;
    } else if (rest.size() > 1 && rest[0] == '<' && is_name_char(rest[1]) && rest[1] != '!') {
      out.root = name_at(i + 1);
      return out;
    } else {
      return out;
    }
  }
}

// The foreign text formats, told by their first bytes (after a byte order mark and, for .dvg,
// white space): "mvg" then a blank (Vitelotte), '[' (harry75369's .dvg).
bool looks_like_mvg(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text.substr(0, 3) == "mvg" && (text.size() == 3 || is_space(text[3]));
}
bool looks_like_dvg(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t i = 0;
  while (i < text.size() && is_space(text[i])) ++i;
  return i < text.size() && text[i] == '[';
}

std::string describe(const Declared& d) {
  if (!d.doctype.empty()) return "its DOCTYPE is '" + d.doctype + "'";
  if (!d.root.empty()) return "its root element is <" + d.root + ">";
  return "it does not start like an XML document";
}

}  // namespace

Result<LoadedDocument> load_document(const std::string& path, const ReadLimits& limits) {
  Result<std::string> bytes = read_file(path, limits.max_file_bytes);
  if (!bytes) return bytes.error();
  return parse_document(*bytes, path, limits);
}

Result<LoadedDocument> parse_document(std::string_view bytes, const std::string& path,
                                      const ReadLimits& limits) {
  const Declared declared = sniff(bytes);
  if (declared.blank) {
    return Error{path +
                 ": the file is empty (expected a CurveSetXML, SceneXML, .dvg or .mvg document)"};
  }
  const bool curve_set = declared.doctype == "CurveSetXML" ||
                         (declared.doctype.empty() && declared.root == "curve_set");
  const bool scene =
      declared.doctype == "SceneXML" || (declared.doctype.empty() && declared.root == "scene");

  LoadedDocument out;
  // Every loaded document carries its junction structure: the file's (checked against its
  // curves) or the one its geometry shows now.
  auto settle_junctions = [&](std::optional<JunctionStructure> stored, const std::string& note) {
    if (!note.empty()) out.warnings.push_back(path + ": " + note + "; the junctions are found from the geometry");
    if (stored) {
      if (Status ok = check_structure(out.document, *stored, kStoredJunctionTolerance); ok) {
        out.document.junctions = std::move(stored);
        out.junctions_stored = true;
        return;
      } else {
        out.warnings.push_back(path + ": the junctions stored in the file do not fit its curves (" +
                               ok.error().message + "); found again from the geometry");
      }
    }
    out.document.junctions = structure_of(find_topology(out.document));
  };
  if (looks_like_mvg(bytes) || looks_like_dvg(bytes)) {
    const bool mvg = looks_like_mvg(bytes);
    Result<ForeignDocument> file =
        mvg ? parse_mvg(bytes, path, limits) : parse_dvg(bytes, path, limits);
    if (!file) return file.error();
    out.document = std::move(file->document);
    out.format = mvg ? FileFormat::kMvg : FileFormat::kDvg;
    out.warnings = std::move(file->warnings);
    settle_junctions(std::nullopt, "");
    return out;
  }
  if (curve_set) {
    Result<detail::CurveFile> file =
        detail::parse_curve_file(bytes, path, limits, detail::CurveFileLayout{});
    if (!file) return file.error();
    out.document = std::move(file->document);
    out.format = FileFormat::kCurveSetXml;
    for (const detail::SkippedElement& e : file->skipped) {
      out.warnings.push_back(path + ":" + std::to_string(e.line) + ": skipped <" + e.name +
                             "> (unknown element)");
    }
    settle_junctions(std::move(file->junctions), file->junction_note);
    return out;
  }
  if (scene) {
    Result<SceneDocument> file = parse_scene_xml(bytes, path, limits);
    if (!file) return file.error();
    out.document = std::move(file->document);
    out.format = FileFormat::kSceneXml;
    for (const std::string& s : file->report.skipped) out.warnings.push_back(path + ": " + s);
    settle_junctions(std::nullopt, "");
    return out;
  }
  return Error{
      path + ": not a diffusion-curve file: " + describe(declared) +
      " (expected <!DOCTYPE CurveSetXML> with <curve_set>, <!DOCTYPE SceneXML> "
      "with <scene>, a .dvg list starting with '[' or an MVG file starting with 'mvg 1.0')"};
}

namespace {

// The reader's rules, checked before writing, so that a save never produces a file that
// cannot be loaded again.
Status check_writable(const Document& doc, const std::string& path) {
  auto fail = [&](const std::string& what) {
    return Status(Error{"cannot save '" + path + "': " + what});
  };
  if (doc.width <= 0 || doc.height <= 0) {
    return fail("the canvas is " + std::to_string(doc.width) + " × " + std::to_string(doc.height) +
                " pixels; both sides must be positive");
  }
  for (std::size_t i = 0; i < doc.paths.size(); ++i) {
    const Path& p = doc.paths[i];
    const std::string curve = "curve " + std::to_string(i + 1) + ": ";
    const std::size_t n = p.points.size();
    if (n < 4 || (n - 1) % 3 != 0) {
      return fail(curve + std::to_string(n) + " control points; a path needs 3m+1 (4, 7, ...)");
    }
    for (const Vec2& q : p.points) {
      if (!is_finite(q)) return fail(curve + "a control point is not finite");
    }
    auto bad_color = [](const ColorStop& s) {
      for (const double c : {s.color.r, s.color.g, s.color.b}) {
        if (!(c >= 0.0 && c <= 255.0)) return true;  // also catches NaN
      }
      return !std::isfinite(s.u);
    };
    for (const auto* stops : {&p.left, &p.right}) {
      for (const ColorStop& s : *stops) {
        if (bad_color(s)) return fail(curve + "a colour stop is not finite or not in 0..255");
      }
    }
    for (const BlurStop& b : p.blur) {
      if (!std::isfinite(b.u) || !(b.sigma >= 0.0) || !std::isfinite(b.sigma)) {
        return fail(curve + "a blur stop is not finite or negative");
      }
    }
  }
  return Status::success();
}

}  // namespace

Status save_document(const Document& doc, const std::string& path) {
  if (is_image_name(path))
    return Error{"cannot save a document as '" + path +
                 "': that is an image's name (dcshape render FILE -o OUT.png or OUT.svg makes images; documents are "
                 ".xml, .dvg or .mvg)"};
  if (Result<FileFormat> named = format_for_extension(path); named && *named != FileFormat::kCurveSetXml) {
    Result<SavedDocument> saved = save_document_as(doc, path);
    if (!saved) return saved.error();
    return {};
  }
  if (Status s = check_writable(doc, path); !s) return s;
  return write_file_atomically(path, write_curveset_xml(doc));
}

const char* format_name(FileFormat format) {
  switch (format) {
    case FileFormat::kCurveSetXml:
      return "CurveSetXML";
    case FileFormat::kSceneXml:
      return "SceneXML";
    case FileFormat::kDvg:
      return "dvg";
    case FileFormat::kMvg:
      return "mvg";
  }
  return "unknown";
}

bool is_image_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
  std::string ext = path.substr(dot);
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  for (const char* image : {".png", ".svg", ".jpg", ".jpeg", ".apng", ".webp", ".gif", ".mp4", ".webm"})
    if (ext == image) return true;
  return false;
}

Result<FileFormat> format_for_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  std::string ext;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    ext = path.substr(dot);
    for (char& c : ext)
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  if (ext == ".xml") return FileFormat::kCurveSetXml;
  if (ext == ".dvg") return FileFormat::kDvg;
  if (ext == ".mvg") return FileFormat::kMvg;
  return Error{
      "cannot save '" + path + "': " +
      (ext.empty() ? std::string("it has no extension") : "unknown extension '" + ext + "'") +
      " (expected .xml for CurveSetXML, .dvg or .mvg)"};
}

Result<SavedDocument> save_document_as(const Document& doc, const std::string& path) {
  Result<FileFormat> format = format_for_extension(path);
  if (!format) return format.error();
  if (Status s = check_writable(doc, path); !s) return s.error();
  SavedDocument out;
  out.format = *format;
  std::string text;
  if (*format == FileFormat::kCurveSetXml) {
    text = write_curveset_xml(doc);
  } else {
    ForeignText written = *format == FileFormat::kDvg ? write_dvg(doc) : write_mvg(doc);
    text = std::move(written.text);
    out.lost = std::move(written.lost);
  }
  if (Status s = write_file_atomically(path, text); !s) return s.error();
  return out;
}

}  // namespace dcshape
