// CurveSetXML reading and writing, and the <curve> reader shared with SceneXML.
//
// Index: strict number parsing · Source (line numbers and messages) · CurveReader (one <curve>,
// parameterized by CurveConventions) · repeated attributes · detail::parse_curve_file (root,
// canvas, curves) · parse_curveset_xml · writer.
//
// The reader never trusts the file: counts are recomputed from the children, every number is
// parsed strictly and range-checked, totals are bounded by ReadLimits before anything is
// allocated for them, and every message carries the file name and the line of the offending
// element or attribute. pugixml parses without recursion and our traversals are iterative or a
// fixed number of levels deep, so a deeply nested file cannot exhaust the stack.
// fuzz/curveset_xml_fuzz.cpp and fuzz/scene_xml_fuzz.cpp fuzz all of it (scripts/fuzz.sh).
#include "dcshape/formats/curveset_xml.h"

#include "dcshape/formats/junction_attributes.h"
#include "dcshape/model/groups.h"
#include "dcshape/model/junctions.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <pugixml.hpp>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace dcshape {

namespace {

// ---------------------------------------------------------------------------------------------
// Strict number parsing.

struct ParsedNumber {
  double value = 0.0;
  const char* problem = nullptr;  ///< nullptr when the text is a finite number
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// The whole of `text` must be one decimal number (surrounding whitespace and a leading '+'
// allowed); "12abc", "1,5", "" and hexadecimal are rejected, as are NaN and infinities, which
// would poison every computation downstream.
ParsedNumber parse_number(std::string_view text) {
  std::string_view s = trim(text);
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  ParsedNumber out;
  if (s.empty()) {
    out.problem = "is not a number";
    return out;
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out.value);
  if (ec == std::errc::result_out_of_range) {
    out.problem = "is out of range";
  } else if (ec != std::errc() || end != s.data() + s.size()) {
    out.problem = "is not a number";
  } else if (!std::isfinite(out.value)) {
    out.problem = "is not a finite number";
  }
  return out;
}

// Shortest text that reads back as exactly `v`. Whole numbers are printed as integers, never in
// exponent form (std::to_chars alone writes 100000 as "1e+05", which integer readers misread).
void append_number(std::string& out, double v) {
  char buf[32];
  std::to_chars_result r;
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v));
  } else {
    r = std::to_chars(buf, buf + sizeof buf, v);  // 32 characters hold any double
  }
  out.append(buf, r.ptr);
}

std::string number_text(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

// A file's text quoted in a message: bounded, so that a megabyte-long attribute stays readable.
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out(1, '\'');
  out.append(s.substr(0, kMax));
  out.append(s.size() > kMax ? "...'" : "'");
  return out;
}

// ---------------------------------------------------------------------------------------------
// Source: the text being read, for line numbers and messages.

class Source {
 public:
  // `buffer` is the copy pugixml parsed in place; its pointers map back to offsets in `text`.
  Source(std::string_view text, const std::string& name, const std::string& buffer)
      : text_(text), name_(name), buffer_(buffer) {}

  // 1-based line of byte `offset` (CRLF and LF files alike: lines end at '\n'). Lines are
  // counted from the previous answer, not from the start: the reader asks in file order (one
  // line per skipped element, which a hostile file can have 10^6 of), so all the questions
  // together cost one pass over the text instead of one pass each.
  int line_at(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    const auto at = [&](std::size_t i) { return text_.begin() + static_cast<std::ptrdiff_t>(i); };
    if (offset >= cursor_) {
      cursor_line_ += static_cast<int>(std::count(at(cursor_), at(offset), '\n'));
    } else {
      cursor_line_ -= static_cast<int>(std::count(at(offset), at(cursor_), '\n'));
    }
    cursor_ = offset;
    return cursor_line_;
  }
  int line(pugi::xml_node node) const {
    const std::ptrdiff_t offset = node.offset_debug();
    return offset < 0 ? 0 : line_at(static_cast<std::size_t>(offset));
  }
  // The attribute's own line (start tags may span lines); its element's line if the attribute
  // text does not live in the parsed buffer.
  int line(pugi::xml_attribute attr, pugi::xml_node owner) const {
    const auto p = reinterpret_cast<std::uintptr_t>(attr.name());
    const auto begin = reinterpret_cast<std::uintptr_t>(buffer_.data());
    if (p >= begin && p < begin + buffer_.size()) return line_at(p - begin);
    return line(owner);
  }

  Error error(int line, const std::string& what) const {
    if (line <= 0) return Error{name_ + ": " + what};
    return Error{name_ + ":" + std::to_string(line) + ": " + what};
  }

 private:
  std::string_view text_;
  const std::string& name_;
  const std::string& buffer_;
  // line_at's memory: the line of byte cursor_ (a cache, so mutable).
  mutable std::size_t cursor_ = 0;
  mutable int cursor_line_ = 1;
};

// Where in the document an element is, for messages: "curve 3, control point 5".
struct Place {
  int curve = 0;               ///< 1-based; 0: not inside a curve
  const char* item = nullptr;  ///< "control point", "left colour", ...; nullptr: the curve itself
  std::size_t index = 0;       ///< 1-based index of the item within its set

  std::string str() const {
    std::string s = curve > 0 ? "curve " + std::to_string(curve) : std::string();
    if (item != nullptr) {
      if (!s.empty()) s += ", ";
      s += std::string(item) + " " + std::to_string(index);
    }
    return s;
  }
  std::string prefix() const {
    const std::string s = str();
    return s.empty() ? s : s + ": ";
  }
};

// "; it can be raised with ReadLimits::max_canvas_side (dcshape --max-canvas-side)": the
// library's field and the command line's flag (the field's name with dashes).
std::string limit_hint(const char* field) {
  std::string flag = field;
  for (char& c : flag)
    if (c == '_') c = '-';
  return std::string("; it can be raised with ReadLimits::") + field + " (dcshape --" + flag + ")";
}

// Reads numeric attribute `attr` of `element`.
Result<double> read_number(const Source& src, pugi::xml_node element, const char* attr,
                           const Place& place) {
  const pugi::xml_attribute a = element.attribute(attr);
  if (!a) {
    return src.error(src.line(element),
                     place.prefix() + "<" + element.name() + "> has no attribute '" + attr + "'");
  }
  const ParsedNumber n = parse_number(a.value());
  if (n.problem != nullptr) {
    return src.error(src.line(a, element), place.prefix() + "attribute '" + attr + "' " +
                                               n.problem + " (" + quoted(a.value()) + ")");
  }
  return n.value;
}

// Counts element children, so that a set's storage is reserved once (never from nb_* hints).
std::size_t count_elements(pugi::xml_node node) {
  std::size_t n = 0;
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element) ++n;
  }
  return n;
}

// ---------------------------------------------------------------------------------------------
// CurveReader: one <curve> element into a Path.

// Running totals over the whole file, checked against ReadLimits.
struct Totals {
  std::size_t control_points = 0;
  std::size_t stops = 0;
};

class CurveReader {
 public:
  CurveReader(const Source& src, const ReadLimits& limits,
              const detail::CurveConventions& conventions)
      : src_(src), limits_(limits), conv_(conventions) {}

  Result<Path> read(pugi::xml_node curve, int number, Totals& totals) const;

 private:
  Status read_points(pugi::xml_node set, int curve, Totals& totals, Path& path) const;
  Status read_colors(pugi::xml_node set, const char* item_element, const char* item, int curve,
                     Totals& totals, std::vector<ColorStop>& stops, bool& neumann) const;
  Status read_blur(pugi::xml_node set, int curve, Totals& totals, Path& path) const;
  // Checks that every child of `set` is an `item_element`, and adds `count` items (`noun`) to
  // `total` unless that passes `limit` (the ReadLimits field `limit_name`).
  Status check_items(pugi::xml_node set, const char* item_element, int curve, std::size_t count,
                     std::size_t& total, std::size_t limit, const char* limit_name,
                     const char* noun) const;

  const Source& src_;
  const ReadLimits& limits_;
  const detail::CurveConventions& conv_;
};

Status CurveReader::check_items(pugi::xml_node set, const char* item_element, int curve,
                                std::size_t count, std::size_t& total, std::size_t limit,
                                const char* limit_name, const char* noun) const {
  for (pugi::xml_node c = set.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element && std::strcmp(c.name(), item_element) != 0) {
      return src_.error(src_.line(c), Place{curve}.prefix() + "unexpected <" + c.name() + "> in <" +
                                          set.name() + "> (expected <" + item_element + ">)");
    }
  }
  if (count > limit - std::min(limit, total)) {
    return src_.error(src_.line(set), Place{curve}.prefix() + "more than " + std::to_string(limit) +
                                          " " + noun + " in the file" + limit_hint(limit_name));
  }
  total += count;
  return Status::success();
}

Status CurveReader::read_points(pugi::xml_node set, int curve, Totals& totals, Path& path) const {
  const std::size_t count = count_elements(set);
  if (Status s = check_items(set, "control_point", curve, count, totals.control_points,
                             limits_.max_control_points, "max_control_points", "control points");
      !s) {
    return s;
  }
  path.points.reserve(count);
  std::size_t index = 0;
  for (pugi::xml_node p = set.child("control_point"); p; p = p.next_sibling("control_point")) {
    const Place place{curve, "control point", ++index};
    Result<double> x = read_number(src_, p, "x", place);
    if (!x) return x.error();
    Result<double> y = read_number(src_, p, "y", place);
    if (!y) return y.error();
    for (const auto& [attr, v] : {std::pair{"x", *x}, std::pair{"y", *y}}) {
      if (std::abs(v) > limits_.max_abs_coordinate) {
        return src_.error(src_.line(p.attribute(attr), p),
                          place.prefix() + "coordinate " + attr + " = " + number_text(v) +
                              " is beyond the limit of ±" +
                              number_text(limits_.max_abs_coordinate) + " px" +
                              limit_hint("max_abs_coordinate"));
      }
    }
    path.points.push_back(conv_.x_is_row ? Vec2{*y, *x} : Vec2{*x, *y});
  }
  return Status::success();
}

Status CurveReader::read_colors(pugi::xml_node set, const char* item_element, const char* item,
                                int curve, Totals& totals, std::vector<ColorStop>& stops,
                                bool& neumann) const {
  // SceneXML's boundary="Neumann": the side has no values, and its stops (placeholders in the
  // data) are meaningless.
  if (const pugi::xml_attribute b = set.attribute("boundary")) {
    const std::string_view kind = trim(b.value());
    if (kind == "Neumann") {
      neumann = true;
      return Status::success();
    }
    if (kind != "Dirichlet") {
      return src_.error(src_.line(b, set), Place{curve}.prefix() + "unknown boundary " +
                                               quoted(b.value()) + " on <" + set.name() +
                                               "> (expected Neumann or Dirichlet)");
    }
  }
  const std::size_t count = count_elements(set);
  if (Status s = check_items(set, item_element, curve, count, totals.stops, limits_.max_stops,
                             "max_stops", "colour and blur stops");
      !s) {
    return s;
  }
  stops.reserve(count);
  std::size_t index = 0;
  for (pugi::xml_node c = set.child(item_element); c; c = c.next_sibling(item_element)) {
    const Place place{curve, item, ++index};
    double channel[3] = {};  // the file's R, G, B
    for (int k = 0; k < 3; ++k) {
      const char* attr = k == 0 ? "R" : k == 1 ? "G" : "B";
      Result<double> v = read_number(src_, c, attr, place);
      if (!v) return v.error();
      if (*v < 0.0 || *v > 255.0) {
        return src_.error(
            src_.line(c.attribute(attr), c),
            place.prefix() + "colour " + attr + " = " + number_text(*v) + " is outside 0..255");
      }
      channel[k] = *v;
    }
    Result<double> id = read_number(src_, c, "globalID", place);
    if (!id) return id.error();
    const Rgb rgb = conv_.red_blue_swapped ? Rgb{channel[2], channel[1], channel[0]}
                                           : Rgb{channel[0], channel[1], channel[2]};
    stops.push_back(ColorStop{*id / 10.0, rgb});
  }
  return Status::success();
}

Status CurveReader::read_blur(pugi::xml_node set, int curve, Totals& totals, Path& path) const {
  const std::size_t count = count_elements(set);
  if (Status s = check_items(set, "best_scale", curve, count, totals.stops, limits_.max_stops,
                             "max_stops", "colour and blur stops");
      !s) {
    return s;
  }
  path.blur.reserve(count);
  std::size_t index = 0;
  for (pugi::xml_node c = set.child("best_scale"); c; c = c.next_sibling("best_scale")) {
    const Place place{curve, "blur point", ++index};
    Result<double> value = read_number(src_, c, "value", place);
    if (!value) return value.error();
    if (*value < 0.0) {
      return src_.error(src_.line(c.attribute("value"), c),
                        place.prefix() + "blur value " + number_text(*value) +
                            " is negative (it is a σ in pixels)");
    }
    Result<double> id = read_number(src_, c, "globalID", place);
    if (!id) return id.error();
    path.blur.push_back(BlurStop{*id / 10.0, *value});
  }
  return Status::success();
}

std::string print_raw(pugi::xml_node node) {
  struct StringWriter : pugi::xml_writer {
    std::string text;
    void write(const void* data, std::size_t size) override {
      text.append(static_cast<const char*>(data), size);
    }
  } writer;
  node.print(writer, "", pugi::format_raw, pugi::encoding_utf8);
  return std::move(writer.text);
}

// Serializes an element for Path::kept_elements: raw (no added whitespace), in the form that
// reads back to itself, so that every later save writes the same text. Printing once is not
// enough: text the parser would change on the next read is printed as it is held, e.g. a
// whitespace-only text node written with character references ("&#10;  ") is printed as raw
// whitespace, which the next read drops, and "&#13;" as a raw CR, which it turns into LF. Reading
// the printed text once more and printing that settles it (found by fuzz/curveset_xml_fuzz.cpp).
std::string serialize(pugi::xml_node node) {
  std::string once = print_raw(node);
  pugi::xml_document again;
  if (!again.load_buffer(once.data(), once.size(), pugi::parse_default, pugi::encoding_utf8)) {
    return once;  // pugixml reads what it printed; keep the first form should it ever not
  }
  return print_raw(again.document_element());
}

Result<Path> CurveReader::read(pugi::xml_node curve, int number, Totals& totals) const {
  Path path;
  for (pugi::xml_attribute a = curve.first_attribute(); a; a = a.next_attribute()) {
    // nb_* are hints, recomputed on write; everything else rides along untouched.
    const std::string_view n = a.name();
    if (n == "nb_control_points" || n == "nb_left_colors" || n == "nb_right_colors" ||
        n == "nb_blur_points") {
      continue;
    }
    if (n == kGroupsAttribute) {
      for (const std::string& g : split_groups(a.value()))
        if (std::find(path.groups.begin(), path.groups.end(), g) == path.groups.end()) path.groups.push_back(g);
      continue;
    }
    path.kept_attributes.emplace_back(a.name(), a.value());
  }

  // The file's left set is the viewer's left in CurveSetXML and the viewer's right in SceneXML.
  std::vector<ColorStop>& file_left = conv_.left_right_swapped ? path.right : path.left;
  std::vector<ColorStop>& file_right = conv_.left_right_swapped ? path.left : path.right;
  bool& file_left_neumann = conv_.left_right_swapped ? path.right_neumann : path.left_neumann;
  bool& file_right_neumann = conv_.left_right_swapped ? path.left_neumann : path.right_neumann;

  pugi::xml_node points_set;
  bool seen[4] = {};  // control points, left, right, blur: each set at most once
  for (pugi::xml_node c = curve.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    const std::string_view n = c.name();
    const int kind = n == "control_points_set" ? 0
                     : n == "left_colors_set"  ? 1
                     : n == "right_colors_set" ? 2
                     : n == "blur_points_set"  ? 3
                                               : -1;
    if (kind < 0) {
      path.kept_elements.push_back(serialize(c));
      continue;
    }
    if (seen[kind]) {
      return src_.error(src_.line(c),
                        Place{number}.prefix() + "more than one <" + std::string(n) + ">");
    }
    seen[kind] = true;
    Status s;
    switch (kind) {
      case 0:
        points_set = c;
        s = read_points(c, number, totals, path);
        break;
      case 1:
        s = read_colors(c, "left_color", "left colour", number, totals, file_left,
                        file_left_neumann);
        break;
      case 2:
        s = read_colors(c, "right_color", "right colour", number, totals, file_right,
                        file_right_neumann);
        break;
      default:
        s = read_blur(c, number, totals, path);
        break;
    }
    if (!s) return s.error();
  }

  const std::size_t n = path.points.size();
  if (n < 4 || (n - 1) % 3 != 0) {
    return src_.error(src_.line(points_set ? points_set : curve),
                      Place{number}.prefix() + "has " + std::to_string(n) + " control points, " +
                          (n < 4 ? "fewer than 4" : "not 3m+1") +
                          " (a path of m cubic segments has 3m+1: 4, 7, 10, ...)");
  }
  path.normalize_stops();
  return path;
}

// ---------------------------------------------------------------------------------------------
// The document: root, canvas, curves.

Result<int> read_canvas_side(const Source& src, pugi::xml_node root, const char* attr,
                             const ReadLimits& limits) {
  Result<double> v = read_number(src, root, attr, Place{});
  if (!v) return v.error();
  const int line = src.line(root.attribute(attr), root);
  const std::string what = std::string("canvas ") + attr + " = " + number_text(*v);
  if (*v <= 0.0) return src.error(line, what + " must be positive");
  if (*v != std::floor(*v)) return src.error(line, what + " is not a whole number of pixels");
  if (*v > limits.max_canvas_side) {
    return src.error(line, what + " is larger than the limit of " +
                               std::to_string(limits.max_canvas_side) + " px" +
                               limit_hint("max_canvas_side"));
  }
  return static_cast<int>(*v);
}

// XML forbids an attribute twice on one element, but pugixml does not check it. A repeated
// attribute would be read once (the first) and kept or written twice, giving a file that other
// XML readers refuse; so it is refused here, wherever it is in the file. One pass over the tree
// (iterative: no recursion on deep files), O(k log k) for an element of k attributes.
Status check_unique_attributes(const Source& src, const pugi::xml_document& xml) {
  std::vector<pugi::xml_attribute> attrs;
  pugi::xml_node node = xml.first_child();
  while (node) {
    if (node.type() == pugi::node_element && node.first_attribute() &&
        node.first_attribute().next_attribute()) {
      attrs.clear();
      for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute()) {
        attrs.push_back(a);
      }
      // Stable: of two equal names, the later one in the file is the one reported.
      std::stable_sort(attrs.begin(), attrs.end(),
                       [](pugi::xml_attribute a, pugi::xml_attribute b) {
                         return std::strcmp(a.name(), b.name()) < 0;
                       });
      for (std::size_t i = 1; i < attrs.size(); ++i) {
        if (std::strcmp(attrs[i - 1].name(), attrs[i].name()) == 0) {
          return src.error(src.line(attrs[i], node),
                           std::string("not well-formed XML: attribute '") + attrs[i].name() +
                               "' appears twice in <" + node.name() + ">");
        }
      }
    }
    // Depth-first, document order.
    if (node.first_child()) {
      node = node.first_child();
      continue;
    }
    while (node && !node.next_sibling()) node = node.parent();
    if (node) node = node.next_sibling();
  }
  return Status::success();
}

bool is_blank(std::string_view text) {
  // A UTF-8 byte order mark alone is still an empty file.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return trim(text).empty();
}

}  // namespace

namespace detail {

Result<CurveFile> parse_curve_file(std::string_view text, const std::string& name,
                                   const ReadLimits& limits, const CurveFileLayout& layout) {
  // pugixml parses a private copy in place: its strings then point into `buffer`, which maps
  // any attribute back to its line. The explicit length means it never reads past the input.
  std::string buffer(text);
  const Source src(text, name, buffer);
  if (is_blank(text)) {
    return src.error(1,
                     std::string("the file is empty (expected a ") + layout.format + " document)");
  }
  pugi::xml_document xml;
  const pugi::xml_parse_result parsed = xml.load_buffer_inplace(
      buffer.data(), buffer.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed) {
    return src.error(
        src.line_at(static_cast<std::size_t>(std::max<std::ptrdiff_t>(parsed.offset, 0))),
        std::string("not well-formed XML: ") + parsed.description());
  }
  if (Status s = check_unique_attributes(src, xml); !s) return s.error();

  pugi::xml_node root;
  for (pugi::xml_node c = xml.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (root) {
      return src.error(src.line(c), std::string("a second root element <") + c.name() +
                                        "> after <" + root.name() + ">");
    }
    root = c;
  }
  if (std::strcmp(root.name(), layout.root) != 0) {
    return src.error(src.line(root), std::string("the root element is <") + root.name() +
                                         ">, expected <" + layout.root + "> (not a " +
                                         layout.format + " file)");
  }

  CurveFile out;
  Document& doc = out.document;
  Result<int> width = read_canvas_side(src, root, "image_width", limits);
  if (!width) return width.error();
  Result<int> height = read_canvas_side(src, root, "image_height", limits);
  if (!height) return height.error();
  if (static_cast<long long>(*width) * *height > limits.max_canvas_pixels) {
    return src.error(src.line(root), "canvas " + std::to_string(*width) + " × " +
                                         std::to_string(*height) + " has more than " +
                                         std::to_string(limits.max_canvas_pixels) + " pixels" +
                                         limit_hint("max_canvas_pixels"));
  }
  doc.width = *width;
  doc.height = *height;

  auto skip = [&](pugi::xml_node c) {
    out.skipped.push_back(SkippedElement{c.name(), src.line(c), count_elements(c)});
  };

  // The element whose children are the <curve>s, and whose unknown attributes are kept.
  pugi::xml_node curves = root;
  if (layout.curve_set != nullptr) {
    curves = pugi::xml_node();
    for (pugi::xml_node c = root.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      if (std::strcmp(c.name(), layout.curve_set) != 0) {
        skip(c);
      } else if (curves) {
        return src.error(src.line(c), std::string("more than one <") + layout.curve_set + ">");
      } else {
        curves = c;
      }
    }
    if (!curves) return out;  // e.g. a scene of gradient meshes only: no paths
  }

  for (pugi::xml_attribute a = curves.first_attribute(); a; a = a.next_attribute()) {
    const std::string_view n = a.name();
    // The canvas and the count are written from the document, so they are never kept: not even
    // on a SceneXML <curve_set> (where the canvas is on <scene>), whose attributes become the
    // root's when the document is saved as CurveSetXML.
    if (n == "nb_curves" || n == "image_width" || n == "image_height") {
      continue;
    }
    if (n == kBackgroundAttribute) {
      const std::optional<Rgb> c = parse_hex_rgb(a.value());
      if (!c) {
        return src.error(src.line(a, curves), std::string("attribute '") + kBackgroundAttribute +
                                                  "' is " + quoted(a.value()) +
                                                  ", expected a colour \"#rrggbb\"");
      }
      doc.background = *c;
      continue;
    }
    doc.kept_attributes.emplace_back(a.name(), a.value());
  }

  const CurveReader reader(src, limits, layout.conventions);
  Totals totals;
  int number = 0;
  for (pugi::xml_node c = curves.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (std::strcmp(c.name(), "curve") != 0) {
      skip(c);
      continue;
    }
    Result<Path> path = reader.read(c, ++number, totals);
    if (!path) return path.error();
    doc.paths.push_back(std::move(path).value());
  }
  // The junction structure dcshape stores (formats/junction_attributes.h) leaves the kept
  // attributes; a malformed one is a note, not an error: the junctions can be found again.
  Result<std::optional<JunctionStructure>> stored = take_junction_structure(doc);
  if (!stored) out.junction_note = stored.error().message;
  else out.junctions = std::move(*stored);
  return out;
}

}  // namespace detail

Result<Document> parse_curveset_xml(std::string_view text, const std::string& name,
                                    const ReadLimits& limits) {
  Result<detail::CurveFile> file =
      detail::parse_curve_file(text, name, limits, detail::CurveFileLayout{});
  if (!file) return file.error();
  if (file->junctions && check_structure(file->document, *file->junctions, kStoredJunctionTolerance))
    file->document.junctions = std::move(file->junctions);
  return std::move(file->document);
}

// ---------------------------------------------------------------------------------------------
// Writer.

namespace {

void append_escaped(std::string& out, std::string_view value) {
  for (const char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      // Raw whitespace in an attribute is normalized to a space by XML readers.
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        out += c;
    }
  }
}

void append_attr(std::string& out, std::string_view name, double v) {
  out += ' ';
  out += name;
  out += "=\"";
  append_number(out, v);
  out += '"';
}

// `reserved`: the attributes the writer writes itself on this element; a kept attribute of the
// same name (which the reader never keeps) would repeat it, which XML forbids. On a <curve>
// (`curve`) the junction attributes are written from the structure too; on the root,
// dcshape_junctions (in `reserved`). A junction name on the other element is kept like any
// other (the fuzzer found dcshape_junctions on a <curve> dropped by a save).
void append_kept(std::string& out, const std::vector<KeptAttribute>& kept,
                 std::initializer_list<std::string_view> reserved, bool curve) {
  for (const auto& [name, value] : kept) {
    if (std::find(reserved.begin(), reserved.end(), name) != reserved.end()) continue;
    if (curve && is_junction_attribute(name)) continue;  // written from the structure
    out += ' ';
    out += name;
    out += "=\"";
    append_escaped(out, value);
    out += '"';
  }
}

// globalID = 10·u, as the integer it almost always is: u = 3/10 gives 3.0000000000000004.
double global_id(double u) {
  const double id = u * 10.0;
  const double rounded = std::round(id);
  return std::abs(id - rounded) <= 1e-9 ? rounded : id;
}

void append_colors(std::string& out, const char* set, const char* item,
                   const std::vector<ColorStop>& stops, bool neumann) {
  out += "  <";
  out += set;
  if (neumann) {
    out += " boundary=\"Neumann\" />\n";
    return;
  }
  out += ">\n";
  for (const ColorStop& s : stops) {
    // The file's channel order: R holds blue, B holds red.
    out += "   <";
    out += item;
    append_attr(out, "G", s.color.g);
    append_attr(out, "R", s.color.b);
    append_attr(out, "globalID", global_id(s.u));
    append_attr(out, "B", s.color.r);
    out += " />\n";
  }
  out += "  </";
  out += set;
  out += ">\n";
}

}  // namespace

std::string write_curveset_xml(const Document& doc) {
  std::string out;
  std::size_t items = 0;
  for (const Path& p : doc.paths) items += p.points.size() + p.left.size() + p.right.size();
  out.reserve(256 + 64 * items);

  out += "<!DOCTYPE CurveSetXML>\n<curve_set";
  append_attr(out, "image_width", doc.width);
  append_attr(out, "image_height", doc.height);
  append_attr(out, "nb_curves", static_cast<double>(doc.paths.size()));
  if (doc.background != Rgb{}) {
    out += ' ';
    out += kBackgroundAttribute;
    out += "=\"" + hex_rgb(doc.background) + "\"";
  }
  append_kept(out, doc.kept_attributes,
              {"image_width", "image_height", "nb_curves", kJunctionsAttribute, kBackgroundAttribute}, false);
  // The junction structure, so that the file opens with the junctions the document has
  // (formats/junction_attributes.h).
  out += ' ';
  out += kJunctionsAttribute;
  out += "=\"1\"";
  const std::vector<std::vector<KeptAttribute>> junction_attributes = curve_junction_attributes(
      doc, doc.junctions ? *doc.junctions : structure_of(find_topology(doc)));
  out += ">\n";
  for (std::size_t pi = 0; pi < doc.paths.size(); ++pi) {
    const Path& p = doc.paths[pi];
    out += " <curve";
    append_attr(out, "nb_control_points", static_cast<double>(p.points.size()));
    append_attr(out, "nb_left_colors", static_cast<double>(p.left_neumann ? 0 : p.left.size()));
    append_attr(out, "nb_right_colors", static_cast<double>(p.right_neumann ? 0 : p.right.size()));
    append_attr(out, "nb_blur_points", static_cast<double>(p.blur.size()));
    append_kept(out, p.kept_attributes,
                {"nb_control_points", "nb_left_colors", "nb_right_colors", "nb_blur_points", kGroupsAttribute}, true);
    if (!p.groups.empty()) {
      out += ' ';
      out += kGroupsAttribute;
      out += "=\"";
      append_escaped(out, join_groups(p.groups));
      out += '"';
    }
    for (const auto& [name, value] : junction_attributes[pi]) {
      out += ' ';
      out += name;
      out += "=\"";
      out += value;
      out += '"';
    }
    out += ">\n  <control_points_set>\n";
    for (const Vec2& q : p.points) {
      // x is the row (display y), y the column (display x).
      out += "   <control_point";
      append_attr(out, "x", q.y);
      append_attr(out, "y", q.x);
      out += " />\n";
    }
    out += "  </control_points_set>\n";
    append_colors(out, "left_colors_set", "left_color", p.left, p.left_neumann);
    append_colors(out, "right_colors_set", "right_color", p.right, p.right_neumann);
    out += "  <blur_points_set>\n";
    for (const BlurStop& b : p.blur) {
      out += "   <best_scale";
      append_attr(out, "value", b.sigma);
      append_attr(out, "globalID", global_id(b.u));
      out += " />\n";
    }
    out += "  </blur_points_set>\n";
    for (const std::string& e : p.kept_elements) {
      out += "  ";
      out += e;
      out += '\n';
    }
    out += " </curve>\n";
  }
  out += "</curve_set>\n";
  return out;
}

}  // namespace dcshape
