// .dvg reading and writing (see dvg.h for the mapping, docs/formats.md for the format).
//
// Index: Lexer (tokens, lines, comments) · DvgReader (list, curves, members, tuple lists, the
// decimal-comma repair) · curve → path · parse_dvg · write_dvg.
//
// A small recursive-descent reader of fixed depth (list → object → tuple list → tuple), so a
// hostile file cannot exhaust the stack; every number is parsed strictly, totals are bounded by
// ReadLimits as they grow. fuzz/dvg_fuzz.cpp fuzzes it (scripts/fuzz.sh).
#include "dcshape/formats/dvg.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "dcshape/model/junctions.h"

namespace dcshape {

namespace {

enum class Tok { kEnd, kPunct, kNumber, kName, kString, kBad };

struct Token {
  Tok kind = Tok::kEnd;
  std::string_view text;  ///< the token (a string's content, without its quotes)
  int line = 0;
};

bool is_ws(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Tokens of a text (the file, or the content of one of its strings), lines counted from
// `first_line`. `--` comments are skipped; the first canvas comment is remembered.
class Lexer {
 public:
  Lexer(std::string_view text, int first_line) : text_(text), line_(first_line) {}

  Token next() {
    if (peeked_) {
      peeked_ = false;
      return peek_;
    }
    return scan();
  }
  const Token& peek() {
    if (!peeked_) {
      peek_ = scan();
      peeked_ = true;
    }
    return peek_;
  }
  int line() const { return line_; }
  std::optional<std::string_view> canvas_comment;  ///< the text after kDvgCanvasComment
  int canvas_line = 0;

 private:
  Token scan() {
    for (;;) {
      while (pos_ < text_.size() && is_ws(text_[pos_])) {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
      if (text_.substr(pos_, 2) != "--") break;
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      const std::string_view comment = text_.substr(pos_, end - pos_);
      if (!canvas_comment && comment.substr(0, kDvgCanvasComment.size()) == kDvgCanvasComment) {
        canvas_comment = comment.substr(kDvgCanvasComment.size());
        canvas_line = line_;
      }
      pos_ = end;
    }
    Token t;
    t.line = line_;
    if (pos_ >= text_.size()) return t;
    const char c = text_[pos_];
    const std::size_t from = pos_;
    if (c == '[' || c == ']' || c == '{' || c == '}' || c == '(' || c == ')' || c == ',' ||
        c == ':') {
      ++pos_;
      t.kind = Tok::kPunct;
    } else if (is_digit(c) || c == '-' || c == '+' || c == '.') {
      // A number's characters; parse_decimal judges them.
      while (pos_ < text_.size() &&
             (is_digit(text_[pos_]) || text_[pos_] == '.' || text_[pos_] == 'e' ||
              text_[pos_] == 'E' ||
              ((text_[pos_] == '-' || text_[pos_] == '+') &&
               (pos_ == from || text_[pos_ - 1] == 'e' || text_[pos_ - 1] == 'E')))) {
        ++pos_;
      }
      t.kind = Tok::kNumber;
    } else if (is_alpha(c)) {
      while (pos_ < text_.size() && (is_alpha(text_[pos_]) || is_digit(text_[pos_]))) ++pos_;
      t.kind = Tok::kName;
    } else if (c == '"') {
      const std::size_t close = text_.find_first_of("\"\\", pos_ + 1);
      if (close == std::string_view::npos || text_[close] == '\\') {
        t.kind = Tok::kBad;
        t.text = close == std::string_view::npos
                     ? "an unterminated string"
                     : "a backslash escape (not supported in .dvg strings)";
        pos_ = text_.size();
        return t;
      }
      t.kind = Tok::kString;
      t.text = text_.substr(from + 1, close - from - 1);
      line_ += static_cast<int>(std::count(t.text.begin(), t.text.end(), '\n'));
      pos_ = close + 1;
      return t;
    } else {
      t.kind = Tok::kBad;
      t.text = text_.substr(pos_, 1);
      ++pos_;
      return t;
    }
    t.text = text_.substr(from, pos_ - from);
    return t;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  bool peeked_ = false;
  Token peek_;
};

std::string describe(const Token& t) {
  switch (t.kind) {
    case Tok::kEnd:
      return "the end of the text";
    case Tok::kString:
      return "a string";
    case Tok::kBad:
      return t.text.size() == 1 ? "the character " + quote_token(t.text) : std::string(t.text);
    default:
      return quote_token(t.text);
  }
}

// One curve as the file has it, before the canvas mapping.
struct RawCurve {
  int line = 0;
  std::vector<Vec2> control;
  struct Color {
    double r, g, b, t;
  };
  std::vector<Color> left, right;
  struct Blur {
    double s, t;
  };
  std::vector<Blur> blur;
};

class DvgReader {
 public:
  DvgReader(std::string_view text, const std::string& name, const ReadLimits& limits)
      : text_(text), name_(name), limits_(limits) {}
  Result<ForeignDocument> read();

 private:
  Error error(int line, const std::string& what) const {
    return Error{
        at_line(name_, line, (curve_ > 0 ? "curve " + std::to_string(curve_) + ": " : "") + what)};
  }
  Status expect(Lexer& lex, char c, const char* where);
  Status object(Lexer& lex, RawCurve& curve);
  // A list of tuples of `arity` numbers, bare or in a string; `what` names an item ("control
  // point"). Each tuple is appended to `out` as `arity` numbers.
  Status tuple_list(Lexer& lex, int arity, const char* what, std::vector<double>& out);
  Status tuples(Lexer& lex, int arity, const char* what, std::vector<double>& out);
  Result<Path> to_path(const RawCurve& raw, int number) const;

  std::string_view text_;
  const std::string& name_;
  const ReadLimits& limits_;
  int curve_ = 0;  ///< 1-based curve being read, for messages; 0 outside curves
  std::size_t points_ = 0, stops_ = 0;
  int width_ = kDvgDefaultWidth, height_ = kDvgDefaultHeight;
  std::vector<std::string> warnings_;
};

Status DvgReader::expect(Lexer& lex, char c, const char* where) {
  const Token t = lex.next();
  if (t.kind == Tok::kPunct && t.text[0] == c) return Status::success();
  return error(t.line, std::string("expected '") + c + "' " + where + ", found " + describe(t));
}

Status DvgReader::tuples(Lexer& lex, int arity, const char* what, std::vector<double>& out) {
  if (Status s =
          expect(lex, '[', std::string("to open the list of ").append(what).append("s").c_str());
      !s)
    return s;
  std::size_t index = 0;
  if (lex.peek().kind == Tok::kPunct && lex.peek().text[0] == ']') {
    lex.next();
    return Status::success();
  }
  for (;;) {
    ++index;
    const std::string item = std::string(what) + " " + std::to_string(index);
    const Token open = lex.next();
    if (!(open.kind == Tok::kPunct && open.text[0] == '(')) {
      return error(open.line, "expected '(' to start " + item + ", found " + describe(open));
    }
    std::vector<Token> numbers;
    for (;;) {
      const Token n = lex.next();
      if (n.kind != Tok::kNumber) {
        return error(n.line, item + ": expected a number, found " + describe(n));
      }
      if (numbers.size() > 8) return error(n.line, item + ": too many numbers");
      numbers.push_back(n);
      const Token sep = lex.next();
      if (sep.kind == Tok::kPunct && sep.text[0] == ')') break;
      if (!(sep.kind == Tok::kPunct && sep.text[0] == ',')) {
        return error(sep.line, item + ": expected ',' or ')', found " + describe(sep));
      }
    }
    // The Python sample's typo: "(0,5,0.5)" for (0.5, 0.5), a decimal comma in s. Blur lists
    // only (where it occurs, and what dvg.h documents); elsewhere three numbers are an error.
    std::string repaired;
    const auto whole = [](std::string_view s) {
      return !s.empty() && std::all_of(s.begin(), s.end(), is_digit);
    };
    if (arity == 2 && numbers.size() == 3 && std::string_view(what) == "blur point" && whole(numbers[0].text) &&
        whole(numbers[1].text)) {
      repaired = std::string(numbers[0].text) + "." + std::string(numbers[1].text);
      warnings_.push_back(at_line(name_, numbers[0].line,
                                  "curve " + std::to_string(curve_) + ", " + item + ": read '(" +
                                      std::string(numbers[0].text) + "," +
                                      std::string(numbers[1].text) + "," +
                                      std::string(numbers[2].text) + ")' as (" + repaired + ", " +
                                      std::string(numbers[2].text) +
                                      "), taking the first comma for a "
                                      "decimal comma"));
      numbers.erase(numbers.begin() + 1);
      numbers[0].text = repaired;
    }
    if (numbers.size() != static_cast<std::size_t>(arity)) {
      return error(open.line, item + ": " + std::to_string(numbers.size()) + " numbers, expected " +
                                  std::to_string(arity));
    }
    std::size_t& total = arity == 2 && std::string_view(what) == "control point" ? points_ : stops_;
    const std::size_t limit = &total == &points_ ? limits_.max_control_points : limits_.max_stops;
    if (++total > limit) {
      return error(open.line,
                   "more than " + std::to_string(limit) + " " +
                       (&total == &points_ ? "control points" : "colour and blur stops") +
                       " in the file; it can be raised with ReadLimits::" +
                       (&total == &points_ ? "max_control_points" : "max_stops"));
    }
    for (const Token& n : numbers) {
      const Decimal d = parse_decimal(n.text);
      if (d.problem != nullptr)
        return error(n.line, item + ": " + quote_token(n.text) + " " + d.problem);
      out.push_back(d.value);
    }
    const Token sep = lex.next();
    if (sep.kind == Tok::kPunct && sep.text[0] == ']') return Status::success();
    if (!(sep.kind == Tok::kPunct && sep.text[0] == ',')) {
      return error(sep.line, "expected ',' or ']' after " + item + ", found " + describe(sep));
    }
  }
}

Status DvgReader::tuple_list(Lexer& lex, int arity, const char* what, std::vector<double>& out) {
  if (lex.peek().kind != Tok::kString) return tuples(lex, arity, what, out);
  // The Python spelling: the list inside a string, evaluated by the program.
  const Token s = lex.next();
  Lexer inner(s.text, s.line);
  if (Status st = tuples(inner, arity, what, out); !st) return st;
  const Token rest = inner.next();
  if (rest.kind != Tok::kEnd) {
    return error(rest.line,
                 std::string("unexpected ") + describe(rest) + " after the list of " + what + "s");
  }
  return Status::success();
}

Status DvgReader::object(Lexer& lex, RawCurve& curve) {
  bool seen[5] = {};
  bool control = false;
  for (;;) {
    const Token key = lex.next();
    if (key.kind == Tok::kPunct && key.text[0] == '}') break;
    if (key.kind != Tok::kName && key.kind != Tok::kString) {
      return error(key.line, "expected a key (id, control, lcolor, rcolor, blur) or '}', found " +
                                 describe(key));
    }
    static constexpr std::string_view kKeys[5] = {"id", "control", "lcolor", "rcolor", "blur"};
    const auto* found = std::find(std::begin(kKeys), std::end(kKeys), key.text);
    if (found == std::end(kKeys)) {
      return error(key.line, "unknown key " + quote_token(key.text) +
                                 " (expected id, control, lcolor, rcolor, blur)");
    }
    const std::size_t k = static_cast<std::size_t>(found - std::begin(kKeys));
    if (seen[k]) return error(key.line, "key " + quote_token(key.text) + " appears twice");
    seen[k] = true;
    if (Status s = expect(lex, ':', "after the key"); !s) return s;
    std::vector<double> v;
    Status s;
    switch (k) {
      case 0: {
        const Token id = lex.next();
        const Decimal d = id.kind == Tok::kNumber ? parse_decimal(id.text) : Decimal{0, "x"};
        if (id.kind != Tok::kNumber || d.problem != nullptr || d.value < 0 ||
            d.value != std::floor(d.value)) {
          return error(id.line, "id: expected a whole number, found " + describe(id));
        }
        break;
      }
      case 1:
        s = tuple_list(lex, 2, "control point", v);
        for (std::size_t i = 0; s && i + 1 < v.size(); i += 2)
          curve.control.push_back({v[i], v[i + 1]});
        control = true;
        break;
      case 2:
      case 3: {
        s = tuple_list(lex, 4, k == 2 ? "left colour" : "right colour", v);
        auto& side = k == 2 ? curve.left : curve.right;
        for (std::size_t i = 0; s && i + 3 < v.size(); i += 4)
          side.push_back({v[i], v[i + 1], v[i + 2], v[i + 3]});
        break;
      }
      default:
        s = tuple_list(lex, 2, "blur point", v);
        for (std::size_t i = 0; s && i + 1 < v.size(); i += 2)
          curve.blur.push_back({v[i], v[i + 1]});
        break;
    }
    if (!s) return s;
    const Token sep = lex.next();
    if (sep.kind == Tok::kPunct && sep.text[0] == '}') break;
    if (!(sep.kind == Tok::kPunct && sep.text[0] == ',')) {
      return error(sep.line, "expected ',' or '}' after " + quote_token(key.text) + ", found " +
                                 describe(sep));
    }
  }
  if (!control) return error(curve.line, "has no control points (key 'control')");
  return Status::success();
}

Result<Path> DvgReader::to_path(const RawCurve& raw, int number) const {
  auto fail = [&](const std::string& what) {
    return Error{at_line(name_, raw.line, "curve " + std::to_string(number) + ": " + what)};
  };
  const std::size_t n = raw.control.size();
  if (n < 2 || (n > 4 && (n - 1) % 3 != 0)) {
    return fail(std::to_string(n) +
                " control points: dcshape reads 2 (a line), 3 (a quadratic) or "
                "3m+1 (m cubic segments: 4, 7, 10, ...)");
  }
  const double w = width_, h = height_;
  Path p;
  for (const Vec2& q : raw.control) {
    const Vec2 px{q.x * w, (1.0 - q.y) * h};
    if (std::abs(px.x) > limits_.max_abs_coordinate ||
        std::abs(px.y) > limits_.max_abs_coordinate) {
      return fail("a control point lies beyond the limit of ±" +
                  number_string(limits_.max_abs_coordinate) +
                  " px; it can be raised with ReadLimits::max_abs_coordinate (dcshape "
                  "--max-abs-coordinate)");
    }
    p.points.push_back(px);
  }
  if (n == 2) {
    const Vec2 a = p.points[0], b = p.points[1];
    p.points = {a, a + (b - a) * (1.0 / 3.0), a + (b - a) * (2.0 / 3.0), b};
  } else if (n == 3) {
    const Vec2 a = p.points[0], c = p.points[1], b = p.points[2];
    p.points = {a, a + (c - a) * (2.0 / 3.0), b + (c - b) * (2.0 / 3.0), b};
  }
  const double m = p.segment_count();
  for (const auto& [in, out, side] :
       {std::tuple{&raw.left, &p.left, "left"}, std::tuple{&raw.right, &p.right, "right"}}) {
    for (std::size_t i = 0; i < in->size(); ++i) {
      const RawCurve::Color& c = (*in)[i];
      for (const double v : {c.r, c.g, c.b}) {
        if (v < 0.0 || v > 1.0) {
          std::string s;
          print_shortest(s, v);
          return fail(std::string(side) + " colour " + std::to_string(i + 1) + ": component " + s +
                      " is outside 0..1");
        }
      }
      out->push_back(ColorStop{
          c.t * m, Rgb{channel_from_unit(c.r), channel_from_unit(c.g), channel_from_unit(c.b)}});
    }
  }
  const double scale = std::min(w, h);
  for (std::size_t i = 0; i < raw.blur.size(); ++i) {
    if (raw.blur[i].s < 0.0)
      return fail("blur point " + std::to_string(i + 1) + ": blur s is negative");
    const double sigma = raw.blur[i].s * scale;
    if (!std::isfinite(sigma) || sigma > limits_.max_abs_coordinate) {
      return fail("blur point " + std::to_string(i + 1) +
                  ": blur s = " + number_string(raw.blur[i].s) + " is a σ beyond the limit of " +
                  number_string(limits_.max_abs_coordinate) +
                  " px (ReadLimits::max_abs_coordinate)");
    }
    p.blur.push_back(BlurStop{raw.blur[i].t * m, sigma});
  }
  p.normalize_stops();
  return p;
}

Result<ForeignDocument> DvgReader::read() {
  std::string_view text = text_;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  Lexer lex(text, 1);
  if (Status s = expect(lex, '[', "at the start of a .dvg file"); !s) return s.error();
  std::vector<RawCurve> raw;
  for (;;) {
    const Token t = lex.next();
    if (t.kind == Tok::kPunct && t.text[0] == ']') break;
    if (t.kind == Tok::kPunct && t.text[0] == ',' && !raw.empty()) continue;
    if (!(t.kind == Tok::kPunct && t.text[0] == '{')) {
      return error(t.line,
                   "expected '{' to start a curve or ']' to end the list, found " + describe(t));
    }
    curve_ = static_cast<int>(raw.size()) + 1;
    RawCurve c;
    c.line = t.line;
    if (Status s = object(lex, c); !s) return s.error();
    raw.push_back(std::move(c));
    curve_ = 0;
  }
  const Token rest = lex.next();
  if (rest.kind != Tok::kEnd)
    return error(rest.line, "unexpected " + describe(rest) + " after the closing ']'");

  ForeignDocument out;
  if (lex.canvas_comment) {
    Lexer cl(*lex.canvas_comment, lex.canvas_line);
    int side[2] = {};
    for (int k = 0; k < 2; ++k) {
      const Token n = cl.next();
      const Decimal d = n.kind == Tok::kNumber ? parse_decimal(n.text) : Decimal{0, "x"};
      if (n.kind != Tok::kNumber || d.problem != nullptr || d.value < 1 ||
          d.value != std::floor(d.value) || d.value > limits_.max_canvas_side) {
        return error(lex.canvas_line,
                     "the canvas comment needs two whole numbers of pixels in 1.." +
                         std::to_string(limits_.max_canvas_side) + " (found " + describe(n) + ")");
      }
      side[k] = static_cast<int>(d.value);
    }
    if (static_cast<long long>(side[0]) * side[1] > limits_.max_canvas_pixels) {
      return error(lex.canvas_line,
                   "the canvas comment names more than " +
                       std::to_string(limits_.max_canvas_pixels) +
                       " pixels; it can be raised with ReadLimits::max_canvas_pixels");
    }
    width_ = side[0];
    height_ = side[1];
  } else {
    out.warnings.push_back(
        name_ + ": the file names no canvas: read on the " + std::to_string(kDvgDefaultWidth) +
        " × " + std::to_string(kDvgDefaultHeight) +
        " px canvas of harry75369's Python program (coordinates are fractions of it)");
  }
  out.document.width = width_;
  out.document.height = height_;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    Result<Path> p = to_path(raw[i], static_cast<int>(i) + 1);
    if (!p) return p.error();
    out.document.paths.push_back(std::move(p).value());
  }
  out.warnings.insert(out.warnings.end(), warnings_.begin(), warnings_.end());
  return out;
}

}  // namespace

Result<ForeignDocument> parse_dvg(std::string_view text, const std::string& name,
                                  const ReadLimits& limits) {
  return DvgReader(text, name, limits).read();
}

// ---------------------------------------------------------------------------------------------
// Writer.

namespace {

constexpr int kDigits = 15;

void append_tuple(std::string& out, std::initializer_list<double> values) {
  out += '(';
  bool first = true;
  for (const double v : values) {
    if (!first) out += ',';
    first = false;
    print_digits(out, v, kDigits);
  }
  out += ')';
}

}  // namespace

ForeignText write_dvg(const Document& doc) {
  ForeignText out;
  std::string& s = out.text;
  const double w = doc.width, h = doc.height, scale = std::min(w, h);
  s += "[ " + std::string(kDvgCanvasComment) + " " + std::to_string(doc.width) + " " +
       std::to_string(doc.height) + "\n";
  std::size_t neumann = 0, grouped = 0, kept = 0, multi = 0;
  for (std::size_t k = 0; k < doc.paths.size(); ++k) {
    const Path& p = doc.paths[k];
    const double m = std::max(1, p.segment_count());
    s += "  {\n    id: " + std::to_string(k) + ",\n    control: [";
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      if (i > 0) s += ',';
      append_tuple(s, {p.points[i].x / w, 1.0 - p.points[i].y / h});
    }
    for (const auto& [name, stops, is_neumann] :
         {std::tuple{"lcolor", &p.left, p.left_neumann},
          std::tuple{"rcolor", &p.right, p.right_neumann}}) {
      s += "],\n    ";
      s += name;
      s += ": [";
      if (is_neumann) {
        ++neumann;
        continue;
      }
      for (std::size_t i = 0; i < stops->size(); ++i) {
        const ColorStop& c = (*stops)[i];
        if (i > 0) s += ',';
        append_tuple(s, {channel_to_unit(c.color.r), channel_to_unit(c.color.g),
                         channel_to_unit(c.color.b), c.u / m});
      }
    }
    s += "],\n    blur: [";
    for (std::size_t i = 0; i < p.blur.size(); ++i) {
      if (i > 0) s += ',';
      append_tuple(s, {p.blur[i].sigma / scale, p.blur[i].u / m});
    }
    s += "]\n  }\n";
    grouped += !p.groups.empty();
    kept += !p.kept_attributes.empty() || !p.kept_elements.empty();
    multi += p.segment_count() > 1;
  }
  s += "]\n";
  auto paths = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " path" : " paths"); };
  if (neumann > 0) {
    out.lost.push_back("dvg has no side without colour values: " + std::to_string(neumann) +
                       " Neumann sides are written without colours (black when read)");
  }
  if (grouped > 0)
    out.lost.push_back("dvg has no groups: the groups of " + paths(grouped) + " are not written");
  if (doc.background != Rgb{}) {
    out.lost.push_back("dvg has no background colour: " + hex_rgb(doc.background) +
                       " is not written (black when read)");
  }
  if (kept > 0 || !doc.kept_attributes.empty()) {
    out.lost.push_back(
        "the CurveSetXML attributes and elements dcshape keeps for a round trip are not written");
  }
  if (multi > 0) {
    out.lost.push_back(
        paths(multi) +
        " of more than one segment are written as their 3m+1 points, "
        "which harry75369's programs would draw as one Bézier of degree 3m, not as m cubics");
  }
  const JunctionStructure js = doc.junctions ? *doc.junctions : structure_of(find_topology(doc));
  if (!js.junctions.empty()) {
    out.lost.push_back("dvg has no junction structure: the " + std::to_string(js.junctions.size()) +
                       " junctions are found again from the geometry when the file is read");
  }
  return out;
}

}  // namespace dcshape
