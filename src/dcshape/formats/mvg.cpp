// Vitelotte MVG reading and writing (see mvg.h for the mapping, docs/formats.md for the format).
//
// Index: line tokens · MvgReader (header, body lines, curves → paths, canvas, warnings) ·
// parse_mvg · write_mvg.
//
// The reader never trusts the file: every number is parsed strictly, a curve index must name a
// curve declared before it (as Vitelotte requires), totals are bounded by ReadLimits as they
// grow, and a curve's data is kept only once a line refers to it, so memory stays proportional
// to what is read. Mesh lines (v, f, n) are counted, not checked: dcshape does not use them.
// fuzz/mvg_fuzz.cpp fuzzes all of it (scripts/fuzz.sh).
#include "dcshape/formats/mvg.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dcshape/model/cubic.h"
#include "dcshape/model/junctions.h"

namespace dcshape {

namespace {

bool is_blank_char(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The whitespace-separated tokens of one line.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : rest_(line) {}
  // The next token; empty at the end of the line.
  std::string_view next() {
    while (!rest_.empty() && is_blank_char(rest_.front())) rest_.remove_prefix(1);
    std::size_t n = 0;
    while (n < rest_.size() && !is_blank_char(rest_[n])) ++n;
    const std::string_view t = rest_.substr(0, n);
    rest_.remove_prefix(n);
    return t;
  }
  std::string_view peek() const {
    Tokens copy = *this;
    return copy.next();
  }
  bool done() const { return peek().empty(); }

 private:
  std::string_view rest_;
};

// What the file says of one curve (a c line), kept once a line refers to it.
struct CurveData {
  bool has_path = false;
  std::vector<Vec2> points;  ///< 3m+1, file coordinates
  struct Stop {
    double t = 0.0;
    Rgb color;
  };
  std::vector<Stop> left;   ///< dcv and dcvLeft
  std::vector<Stop> right;  ///< dcvRight
  bool value_tear = false;  ///< dcvTear, or implied by dcvLeft / dcvRight
};

// Counts of what is skipped, for one warning per kind.
struct Skipped {
  std::size_t vertices = 0, faces = 0, nodes = 0;
  std::size_t gradient_constraints = 0, gradient_tears = 0;
  std::size_t point_constraints = 0;
  std::size_t repeated_paths = 0;
  int repeated_path_line = 0;
  std::size_t unknown = 0;
  int unknown_line = 0;
  std::string unknown_first;
  std::size_t alpha_dropped = 0;
  std::size_t clamped = 0;
};

class MvgReader {
 public:
  MvgReader(std::string_view text, const std::string& name, const ReadLimits& limits)
      : text_(text), name_(name), limits_(limits) {}
  Result<ForeignDocument> read();

 private:
  Error error(const std::string& what) const { return Error{at_line(name_, line_, what)}; }
  // The next line of the file (without its end of line); false at the end.
  bool next_line(std::string_view& line);
  Result<double> number(Tokens& tokens, const char* what);
  Result<std::size_t> curve_index(Tokens& tokens, std::string_view spec);
  Status header_line(std::string_view spec, Tokens& tokens);
  Status body_line(std::string_view spec, Tokens& tokens);
  Status bezier_path(Tokens& tokens);
  Status values(std::string_view spec, Tokens& tokens);
  Status canvas_comment(std::string_view line);
  Result<Document> build(std::vector<std::string>& warnings) const;
  // The curves left out by build(), counted by kind.
  struct Unread {
    std::size_t without_path = 0, without_values = 0, without_segments = 0;
  };
  void warn_skipped(const Unread& unread, std::vector<std::string>& warnings) const;

  std::string_view text_;
  const std::string& name_;
  const ReadLimits& limits_;
  std::size_t pos_ = 0;
  int line_ = 0;

  int coefficients_ = 4;
  bool linear_srgb_ = false;
  bool color_space_none_ = false;
  std::size_t curves_declared_ = 0;
  std::map<std::size_t, CurveData> curves_;
  std::size_t points_ = 0, stops_ = 0;
  Box2 vertex_box_;
  std::optional<std::pair<int, int>> stored_canvas_;
  Skipped skipped_;
};

bool MvgReader::next_line(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const std::size_t end = text_.find('\n', pos_);
  const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
  line = text_.substr(pos_, stop - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = stop + 1;
  ++line_;
  return true;
}

Result<double> MvgReader::number(Tokens& tokens, const char* what) {
  const std::string_view t = tokens.next();
  if (t.empty()) return error(std::string("expected ") + what + " at the end of the line");
  const Decimal d = parse_decimal(t);
  if (d.problem != nullptr)
    return error(std::string(what) + " " + quote_token(t) + " " + d.problem);
  return d.value;
}

Result<std::size_t> MvgReader::curve_index(Tokens& tokens, std::string_view spec) {
  const std::string_view t = tokens.next();
  const std::string s(spec);
  const Decimal d = parse_decimal(t);
  if (t.empty() || d.problem != nullptr || d.value < 0 || d.value != std::floor(d.value)) {
    return error(s + ": expected a curve index, found " + (t.empty() ? "nothing" : quote_token(t)));
  }
  if (d.value >= static_cast<double>(curves_declared_)) {
    return error(s + ": curve " + quote_token(t) + " is not declared (" +
                 std::to_string(curves_declared_) + " 'c' lines before this one)");
  }
  return static_cast<std::size_t>(d.value);
}

Status MvgReader::header_line(std::string_view spec, Tokens& tokens) {
  if (spec == "dim") {
    Result<double> d = number(tokens, "the dimension");
    if (!d) return d.error();
    if (*d != 2) {
      std::string v;
      print_shortest(v, *d);
      return error("dim " + v + ": dcshape reads 2D files only (dim 2)");
    }
  } else if (spec == "coefficients") {
    Result<double> c = number(tokens, "the number of coefficients");
    if (!c) return c.error();
    if (*c != 3 && *c != 4) {
      std::string v;
      print_shortest(v, *c);  // any double: no cast to an integer type
      return error("coefficients " + v +
                   ": dcshape reads colours of 3 (RGB) or 4 (RGBA) coefficients");
    }
    coefficients_ = static_cast<int>(*c);
  } else if (spec == "colorSpace") {
    const std::string_view cs = tokens.next();
    if (cs == "srgb") {
      linear_srgb_ = false;
    } else if (cs == "linear_srgb" || cs == "linear-srgb" || cs == "rgb") {
      linear_srgb_ = true;
    } else if (cs == "none") {
      color_space_none_ = true;
    } else {
      return error("colorSpace " + quote_token(cs) +
                   ": dcshape reads srgb and linear_srgb colours only");
    }
  }
  // attributes, vertices, nodes, faces, parameters and the older element keywords are hints
  // (counts, the mesh's element type) that dcshape does not need.
  return Status::success();
}

Status MvgReader::bezier_path(Tokens& tokens) {
  Result<std::size_t> ci = curve_index(tokens, "bp");
  if (!ci) return ci.error();
  CurveData& curve = curves_[*ci];
  if (curve.has_path) {
    if (skipped_.repeated_paths++ == 0) skipped_.repeated_path_line = line_;
    return Status::success();
  }
  if (tokens.next() != "M") return error("bp: a Bézier path starts with 'M x y'");
  auto point = [&]() -> Result<Vec2> {
    Result<double> x = number(tokens, "a coordinate");
    if (!x) return x.error();
    Result<double> y = number(tokens, "a coordinate");
    if (!y) return y.error();
    for (const double v : {*x, *y}) {
      if (std::abs(v) > limits_.max_abs_coordinate) {
        std::string s;
        print_shortest(s, v);
        return error("bp: coordinate " + s + " is beyond the limit of ±" +
                     number_string(limits_.max_abs_coordinate) +
                     " px; it can be raised with ReadLimits::max_abs_coordinate (dcshape "
                     "--max-abs-coordinate)");
      }
    }
    return Vec2{*x, *y};
  };
  std::vector<Vec2> pts;
  Result<Vec2> first = point();
  if (!first) return first.error();
  pts.push_back(*first);
  char command = 'C';
  while (!tokens.done()) {
    const std::string_view t = tokens.peek();
    if (t.size() == 1 && (t[0] == 'C' || t[0] == 'Q' || t[0] == 'L')) {
      command = t[0];
      tokens.next();
      continue;
    }
    if (t.size() == 1 && ((t[0] >= 'a' && t[0] <= 'z') || (t[0] >= 'A' && t[0] <= 'Z'))) {
      return error("bp: path command " + quote_token(t) +
                   " is not supported (Vitelotte paths use M, L, Q and C)");
    }
    const int n = command == 'C' ? 3 : command == 'Q' ? 2 : 1;
    Vec2 q[3];
    for (int k = 0; k < n; ++k) {
      if (tokens.done()) {
        return error(std::string("bp: an incomplete ") + command + " segment (it needs " +
                     std::to_string(n) + " points)");
      }
      Result<Vec2> p = point();
      if (!p) return p.error();
      q[k] = *p;
    }
    if (points_ + pts.size() + 3 > limits_.max_control_points) {
      return error("more than " + std::to_string(limits_.max_control_points) +
                   " control points in the file; it can be raised with "
                   "ReadLimits::max_control_points (dcshape --max-control-points)");
    }
    // Lines and quadratics become the cubics they are exactly (degree elevation).
    const Vec2 p0 = pts.back();
    if (n == 3) {
      pts.insert(pts.end(), {q[0], q[1], q[2]});
    } else if (n == 2) {
      pts.insert(pts.end(),
                 {p0 + (q[0] - p0) * (2.0 / 3.0), q[1] + (q[0] - q[1]) * (2.0 / 3.0), q[1]});
    } else {
      pts.insert(pts.end(), {p0 + (q[0] - p0) * (1.0 / 3.0), p0 + (q[0] - p0) * (2.0 / 3.0), q[0]});
    }
  }
  points_ += pts.size();
  curve.has_path = true;
  curve.points = std::move(pts);
  return Status::success();
}

Status MvgReader::values(std::string_view spec, Tokens& tokens) {
  Result<std::size_t> ci = curve_index(tokens, spec);
  if (!ci) return ci.error();
  CurveData& curve = curves_[*ci];
  const bool right = spec == "dcvRight";
  if (spec != "dcv") curve.value_tear = true;
  std::vector<CurveData::Stop>& stops = right ? curve.right : curve.left;
  while (!tokens.done()) {
    if (stops_ >= limits_.max_stops) {
      return error("more than " + std::to_string(limits_.max_stops) +
                   " colour stops in the file; it can be raised with ReadLimits::max_stops "
                   "(dcshape --max-stops)");
    }
    Result<double> t = number(tokens, "a curve parameter");
    if (!t) return t.error();
    double c[4] = {0, 0, 0, 1};
    for (int k = 0; k < coefficients_; ++k) {
      if (tokens.done()) {
        std::string at;
        print_shortest(at, *t);
        return error(std::string(spec) + ": the value at t = " + at + " has fewer than " +
                     std::to_string(coefficients_) + " coefficients");
      }
      Result<double> v = number(tokens, "a colour coefficient");
      if (!v) return v.error();
      c[k] = *v;
    }
    for (int k = 0; k < 3; ++k) {
      if (c[k] < 0.0 || c[k] > 1.0) {
        c[k] = std::clamp(c[k], 0.0, 1.0);
        ++skipped_.clamped;
      }
      if (linear_srgb_) {
        c[k] = c[k] <= 0.0031308 ? 12.92 * c[k] : 1.055 * std::pow(c[k], 1.0 / 2.4) - 0.055;
      }
    }
    if (coefficients_ == 4 && c[3] != 1.0) ++skipped_.alpha_dropped;
    stops.push_back(
        {*t, Rgb{channel_from_unit(c[0]), channel_from_unit(c[1]), channel_from_unit(c[2])}});
    ++stops_;
  }
  return Status::success();
}

Status MvgReader::canvas_comment(std::string_view line) {
  line.remove_prefix(kMvgCanvasComment.size());
  Tokens tokens(line);
  Result<double> w = number(tokens, "the canvas width");
  if (!w) return w.error();
  Result<double> h = number(tokens, "the canvas height");
  if (!h) return h.error();
  for (const double v : {*w, *h}) {
    if (v <= 0 || v != std::floor(v) || v > limits_.max_canvas_side) {
      std::string side;
      print_shortest(side, v);
      return error("the canvas comment names a side of " + side + " px (a whole number in 1.." +
                   std::to_string(limits_.max_canvas_side) + ")");
    }
  }
  if (static_cast<long long>(*w) * static_cast<long long>(*h) > limits_.max_canvas_pixels) {
    return error("the canvas comment names more than " + std::to_string(limits_.max_canvas_pixels) +
                 " pixels; it can be raised with ReadLimits::max_canvas_pixels");
  }
  stored_canvas_ = {static_cast<int>(*w), static_cast<int>(*h)};
  return Status::success();
}

Status MvgReader::body_line(std::string_view spec, Tokens& tokens) {
  if (spec == "v") {
    ++skipped_.vertices;
    // The coordinates size the canvas of a file without any Bézier path.
    Result<double> x = number(tokens, "a vertex coordinate");
    if (!x) return x.error();
    Result<double> y = number(tokens, "a vertex coordinate");
    if (!y) return y.error();
    if (std::abs(*x) <= limits_.max_abs_coordinate && std::abs(*y) <= limits_.max_abs_coordinate) {
      vertex_box_.add(Vec2{*x, *y});
    }
  } else if (spec == "f" || spec == "fs") {
    ++skipped_.faces;
  } else if (spec == "n") {
    ++skipped_.nodes;
  } else if (spec == "c") {
    ++curves_declared_;
  } else if (spec == "bp") {
    return bezier_path(tokens);
  } else if (spec == "dcv" || spec == "dcvLeft" || spec == "dcvRight") {
    return values(spec, tokens);
  } else if (spec == "dcvTear") {
    Result<std::size_t> ci = curve_index(tokens, spec);
    if (!ci) return ci.error();
    curves_[*ci].value_tear = true;
  } else if (spec == "dcg" || spec == "dcgLeft" || spec == "dcgRight") {
    ++skipped_.gradient_constraints;
  } else if (spec == "dcgTear") {
    ++skipped_.gradient_tears;
  } else if (spec == "pvc" || spec == "pgc") {
    ++skipped_.point_constraints;
  } else {
    if (skipped_.unknown++ == 0) {
      skipped_.unknown_line = line_;
      skipped_.unknown_first = std::string(spec.substr(0, 40));
    }
  }
  return Status::success();
}

bool is_header_keyword(std::string_view s) {
  for (const char* k : {"dim", "coefficients", "attributes", "colorSpace", "vertices", "nodes",
                        "faces", "parameters", "linear", "quadratic", "morley", "fv", "mesh"}) {
    if (s == k) return true;
  }
  return false;
}

Result<ForeignDocument> MvgReader::read() {
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
  std::string_view line;
  if (!next_line(line)) return Error{name_ + ": the file is empty (expected 'mvg 1.0')"};
  {
    Tokens first(line);
    const std::string_view magic = first.next();
    const std::string_view version = first.next();
    if (magic != "mvg") return error("not an MVG file: the first line is not 'mvg 1.0'");
    if (version != "1.0") {
      return error("MVG version " + quote_token(version) + " is not supported (expected 1.0)");
    }
  }
  bool header = true;
  while (next_line(line)) {
    // Vitelotte skips comments and lines that start with a space.
    if (line.empty() || is_blank_char(line.front())) continue;
    if (line.front() == '#') {
      if (line.substr(0, kMvgCanvasComment.size()) == kMvgCanvasComment) {
        if (Status s = canvas_comment(line); !s) return s.error();
      }
      continue;
    }
    Tokens tokens(line);
    const std::string_view spec = tokens.next();
    if (header && is_header_keyword(spec)) {
      if (Status s = header_line(spec, tokens); !s) return s.error();
      continue;
    }
    header = false;
    if (Status s = body_line(spec, tokens); !s) return s.error();
  }
  ForeignDocument out;
  Result<Document> doc = build(out.warnings);
  if (!doc) return doc.error();
  out.document = std::move(doc).value();
  return out;
}

Result<Document> MvgReader::build(std::vector<std::string>& warnings) const {
  Document doc;
  Unread unread;
  unread.without_path = curves_declared_;
  std::size_t& without_path = unread.without_path;
  std::size_t& without_values = unread.without_values;
  std::size_t& without_segments = unread.without_segments;
  for (const auto& [index, curve] : curves_) {
    if (!curve.has_path) continue;
    --without_path;
    if (curve.points.size() < 4) {
      ++without_segments;
      continue;
    }
    const bool torn = curve.value_tear || !curve.right.empty();
    if (curve.left.empty() && (!torn || curve.right.empty())) {
      ++without_values;
      continue;
    }
    Path p;
    p.points = curve.points;
    const double m = static_cast<double>(p.segment_count());
    auto stops = [m](const std::vector<CurveData::Stop>& in) {
      std::vector<ColorStop> s;
      s.reserve(in.size());
      for (const CurveData::Stop& v : in) s.push_back(ColorStop{v.t * m, v.color});
      return s;
    };
    p.left = stops(curve.left);
    if (torn) {
      p.right = stops(curve.right);
      p.left_neumann = curve.left.empty();
      p.right_neumann = curve.right.empty();
    } else {
      p.right = p.left;
    }
    p.normalize_stops();
    doc.paths.push_back(std::move(p));
  }

  // The canvas: the one written in the file, or the paths' box (the vertices' without paths).
  // Vitelotte's y points up, dcshape's down: y' = top − y.
  double left = 0.0, top = 0.0;
  if (stored_canvas_) {
    doc.width = stored_canvas_->first;
    doc.height = stored_canvas_->second;
    top = doc.height;
  } else {
    Box2 box;
    for (const Path& p : doc.paths) {
      for (int s = 0; s < p.segment_count(); ++s) box.add(p.segment(s).bounds());
    }
    if (box.empty()) box = vertex_box_;
    if (box.empty()) {
      return Error{name_ +
                   ": nothing to read: no curve has a Bézier path (bp) with colour "
                   "values, and there is no vertex to size a canvas"};
    }
    // Whole pixels outward, a coordinate within 0.01 px of a whole number being taken as it.
    const double x0 = std::floor(box.min.x + 0.01), y0 = std::floor(box.min.y + 0.01);
    const double x1 = std::ceil(box.max.x - 0.01), y1 = std::ceil(box.max.y - 0.01);
    const double w = std::max(1.0, x1 - x0), h = std::max(1.0, y1 - y0);
    if (w > limits_.max_canvas_side || h > limits_.max_canvas_side ||
        w * h > static_cast<double>(limits_.max_canvas_pixels)) {
      return Error{name_ + ": the drawing spans " + number_string(w) + " × " + number_string(h) +
                   " px, beyond the canvas limits; they can be raised with "
                   "ReadLimits::max_canvas_side and max_canvas_pixels (dcshape --max-canvas-side, "
                   "--max-canvas-pixels)"};
    }
    doc.width = static_cast<int>(w);
    doc.height = static_cast<int>(h);
    left = x0;
    top = y0 + h;
  }
  for (Path& p : doc.paths)
    for (Vec2& q : p.points) q = Vec2{q.x - left, top - q.y};

  warn_skipped(unread, warnings);
  return doc;
}

void MvgReader::warn_skipped(const Unread& unread, std::vector<std::string>& warnings) const {
  const std::size_t without_path = unread.without_path, without_values = unread.without_values,
                    without_segments = unread.without_segments;
  auto count = [](std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  const std::string& n = name_;
  // The vertices dcshape writes (one per path, no face) are no mesh.
  const bool own_vertices = stored_canvas_ && skipped_.faces == 0 && skipped_.nodes == 0;
  if (skipped_.faces + skipped_.vertices + skipped_.nodes > 0 && !own_vertices) {
    std::string s = n + ": skipped " + count(skipped_.faces, "mesh face", "mesh faces") + " and " +
                    count(skipped_.vertices, "vertex", "vertices");
    if (skipped_.nodes > 0) s += " and " + count(skipped_.nodes, "node", "nodes");
    warnings.push_back(s + " (dcshape diffuses over the canvas, not a mesh)");
  }
  if (without_path > 0) {
    warnings.push_back(n + ": skipped " + count(without_path, "curve", "curves") +
                       " without a Bézier path (bp): mesh-only boundaries");
  }
  if (without_segments > 0) {
    warnings.push_back(n + ": skipped " + count(without_segments, "Bézier path", "Bézier paths") +
                       " of a single point (no segment)");
  }
  if (without_values > 0) {
    warnings.push_back(n + ": skipped " + count(without_values, "curve", "curves") +
                       " with a Bézier path but no colour values (dcv…): gradient-only curves are "
                       "not supported");
  }
  if (skipped_.gradient_constraints + skipped_.gradient_tears > 0) {
    warnings.push_back(
        n + ": skipped " +
        count(skipped_.gradient_constraints, "gradient constraint", "gradient constraints") +
        " (dcg, dcgLeft, dcgRight) and " +
        count(skipped_.gradient_tears, "gradient tear", "gradient tears") +
        " (dcgTear) (not supported)");
  }
  if (skipped_.point_constraints > 0) {
    warnings.push_back(n + ": skipped " +
                       count(skipped_.point_constraints, "point constraint", "point constraints") +
                       " (pvc, pgc) (not supported)");
  }
  if (skipped_.repeated_paths > 0) {
    warnings.push_back(at_line(
        n, skipped_.repeated_path_line,
        "ignored " + count(skipped_.repeated_paths, "second Bézier path", "second Bézier paths") +
            " of a curve that has one (as Vitelotte does)"));
  }
  if (skipped_.unknown > 0) {
    warnings.push_back(
        at_line(n, skipped_.unknown_line,
                "skipped " + count(skipped_.unknown, "line", "lines") +
                    " of unknown kind (the first: " + quote_token(skipped_.unknown_first) + ")"));
  }
  if (skipped_.alpha_dropped > 0) {
    warnings.push_back(n + ": ignored the alpha of " +
                       count(skipped_.alpha_dropped, "colour stop", "colour stops") +
                       " (not 1; dcshape colours are opaque)");
  }
  if (skipped_.clamped > 0) {
    warnings.push_back(n + ": clamped " +
                       count(skipped_.clamped, "colour component", "colour components") +
                       " to 0..1");
  }
  if (color_space_none_)
    warnings.push_back(n + ": colorSpace none: the values are read as sRGB colours");
}

}  // namespace

Result<ForeignDocument> parse_mvg(std::string_view text, const std::string& name,
                                  const ReadLimits& limits) {
  return MvgReader(text, name, limits).read();
}

// ---------------------------------------------------------------------------------------------
// Writer.

namespace {

// A document point in the file's frame: y up from the canvas's bottom edge.
void append_point(std::string& out, Vec2 p, double height) {
  out += ' ';
  print_shortest(out, p.x);
  out += ' ';
  print_shortest(out, height - p.y);
}

void append_values(std::string& out, const char* spec, std::size_t k,
                   const std::vector<ColorStop>& stops, double m) {
  out += spec;
  out += ' ';
  out += std::to_string(k);
  for (const ColorStop& s : stops) {
    out += "  ";
    print_shortest(out, s.u / m);
    for (const double c : {s.color.r, s.color.g, s.color.b}) {
      out += ' ';
      print_shortest(out, channel_to_unit(c));
    }
    out += " 1";
  }
  out += '\n';
}

}  // namespace

ForeignText write_mvg(const Document& doc) {
  ForeignText out;
  std::string& s = out.text;
  s += "mvg 1.0\ndim 2\ncoefficients 4\nattributes none\ncolorSpace srgb\n";
  s += "vertices " + std::to_string(doc.paths.size()) + "\nnodes 0\nfaces 0\n";
  s += std::string(kMvgCanvasComment) + " " + std::to_string(doc.width) + " " +
       std::to_string(doc.height) + "\n";
  s += "# Written by dcshape: curves, their Bezier paths and colours; no mesh.\n";
  for (const Path& p : doc.paths) {
    s += 'v';
    append_point(s, p.points.empty() ? Vec2{} : p.points.front(), doc.height);
    s += '\n';
  }
  std::size_t blurred = 0, grouped = 0, kept = 0, both_neumann = 0, empty_sides = 0;
  for (std::size_t k = 0; k < doc.paths.size(); ++k) {
    const Path& p = doc.paths[k];
    const int m = p.segment_count();
    // A curve on vertex k with no edge: Vitelotte's reader needs a c line before the bp line.
    s += "c " + std::to_string(k) + " 0\n";
    s += "bp " + std::to_string(k) + " M";
    append_point(s, p.points.front(), doc.height);
    for (int seg = 0; seg < m; ++seg) {
      s += seg == 0 ? " C" : "  ";
      for (int i = 1; i <= 3; ++i) append_point(s, p.points[3 * seg + i], doc.height);
    }
    s += '\n';
    // A side that is neither Neumann nor has stops is black (Path::left_color).
    const std::vector<ColorStop> black{ColorStop{0.0, Rgb{}}};
    const std::vector<ColorStop>& left = p.left.empty() && !p.left_neumann ? black : p.left;
    const std::vector<ColorStop>& right = p.right.empty() && !p.right_neumann ? black : p.right;
    empty_sides += (p.left.empty() && !p.left_neumann) + (p.right.empty() && !p.right_neumann);
    if (!p.left_neumann && !p.right_neumann && left == right) {
      append_values(s, "dcv", k, left, m);
    } else {
      s += "dcvTear " + std::to_string(k) + "\n";
      if (!p.left_neumann) append_values(s, "dcvLeft", k, left, m);
      if (!p.right_neumann) append_values(s, "dcvRight", k, right, m);
      both_neumann += p.left_neumann && p.right_neumann;
    }
    blurred += !p.blur.empty();
    grouped += !p.groups.empty();
    kept += !p.kept_attributes.empty() || !p.kept_elements.empty();
  }
  auto paths = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " path" : " paths"); };
  if (blurred > 0)
    out.lost.push_back("mvg has no blur: the blur stops of " + paths(blurred) + " are not written");
  if (grouped > 0)
    out.lost.push_back("mvg has no groups: the groups of " + paths(grouped) + " are not written");
  if (doc.background != Rgb{}) {
    out.lost.push_back("mvg has no background colour: " + hex_rgb(doc.background) +
                       " is not written (black when read)");
  }
  if (kept > 0 || !doc.kept_attributes.empty()) {
    out.lost.push_back(
        "the CurveSetXML attributes and elements dcshape keeps for a round trip are not written");
  }
  if (both_neumann > 0) {
    out.lost.push_back(paths(both_neumann) +
                       " with no colour on either side (Neumann) are written without values, and "
                       "a reader skips them");
  }
  if (empty_sides > 0) {
    out.lost.push_back(std::to_string(empty_sides) +
                       " sides without colour stops (black) are written as one black stop");
  }
  const JunctionStructure js = doc.junctions ? *doc.junctions : structure_of(find_topology(doc));
  if (!js.junctions.empty()) {
    out.lost.push_back("mvg has no junction structure: the " + std::to_string(js.junctions.size()) +
                       " junctions are found again from the geometry when the file is read");
  }
  return out;
}

}  // namespace dcshape
