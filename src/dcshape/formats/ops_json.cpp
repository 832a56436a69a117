#include "dcshape/formats/ops_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "dcshape/formats/json_depth.h"
#include "dcshape/formats/json_values.h"
#include "dcshape/model/segment_split.h"

namespace dcshape {

namespace {

using json = nlohmann::json;

constexpr double kMaxCoordinate = 1e6;  // pixels: points and offsets of a batch

Result<int> integer_field(const json& o, const char* key, const std::string& name, const std::string& at) {
  if (!o.contains(key)) return field_error(name, at + "." + key, "missing");
  const json& v = o[key];
  if (!v.is_number_integer() || v.get<long long>() < -1000000000LL || v.get<long long>() > 1000000000LL)
    return field_error(name, at + "." + key, "expected a whole number, found " + v.dump());
  return int(v.get<long long>());
}

Result<double> number_field(const json& o, const char* key, const std::string& name, const std::string& at) {
  if (!o.contains(key)) return field_error(name, at + "." + key, "missing");
  return json_number(o[key], name, at + "." + key);
}

Result<bool> bool_field(const json& o, const char* key, bool fallback, const std::string& name, const std::string& at) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_boolean()) return field_error(name, at + "." + key, "expected true or false");
  return o[key].get<bool>();
}

// [r, g, b] (0–255 each) or "#rrggbb".
Result<Rgb> color_field(const json& o, const char* key, const std::string& name, const std::string& at) {
  const std::string where = at + "." + key;
  if (!o.contains(key)) return field_error(name, where, "missing (a colour: [r, g, b] 0-255, or \"#rrggbb\")");
  const json& v = o[key];
  if (v.is_string()) {
    const std::optional<Rgb> c = parse_hex_rgb(v.get<std::string>());
    if (!c) return field_error(name, where, "expected \"#rrggbb\", found " + v.dump());
    return *c;
  }
  if (!v.is_array() || v.size() != 3) return field_error(name, where, "expected [r, g, b] (0-255) or \"#rrggbb\"");
  double c[3];
  for (int k = 0; k < 3; ++k) {
    Result<double> x = json_number(v[std::size_t(k)], name, where + "[" + std::to_string(k) + "]");
    if (!x) return x.error();
    if (!(*x >= 0 && *x <= 255)) return field_error(name, where, "a channel outside [0, 255]");
    c[k] = *x;
  }
  return Rgb{c[0], c[1], c[2]};
}

Result<Side> side_field(const json& o, bool both_allowed, const std::string& name, const std::string& at) {
  if (!o.contains("side")) return field_error(name, at + ".side", both_allowed ? "missing (left, right or both)" : "missing (left or right)");
  const json& v = o["side"];
  const std::string s = v.is_string() ? v.get<std::string>() : "";
  if (s == "left") return Side::kLeft;
  if (s == "right") return Side::kRight;
  if (s == "both" && both_allowed) return Side::kBoth;
  return field_error(name, at + ".side",
                     std::string("expected ") + (both_allowed ? "\"left\", \"right\" or \"both\"" : "\"left\" or \"right\"") +
                         ", found " + v.dump());
}

Result<PathEnd> end_field(const json& o, const char* key, const std::string& name, const std::string& at) {
  const std::string where = at + "." + key;
  if (!o.contains(key) || !o[key].is_object())
    return field_error(name, where, "expected {\"path\": p, \"end\": \"start\" or \"end\"}");
  Result<int> p = integer_field(o[key], "path", name, where);
  if (!p) return p.error();
  const json& e = o[key].contains("end") ? o[key]["end"] : json();
  if (!e.is_string() || (e.get<std::string>() != "start" && e.get<std::string>() != "end"))
    return field_error(name, where + ".end", "expected \"start\" or \"end\"");
  return PathEnd{*p, e.get<std::string>() == "end"};
}

// Reads the op at ops[k] into `op` (its fields by its name).
Status read_op(const json& o, const std::string& name, const std::string& at, AuthoringOp& op) {
#define DC_TRY(var, expr)                  \
  auto var = (expr);                       \
  if (!var) return var.error();
  const std::string& kind = op.op;
  static const char* const kKnown[] = {"add_path",          "delete_path",     "reverse",         "duplicate",
                                       "split",             "merge_joint",     "join",            "add_color_stop",
                                       "set_color_stop",    "move_color_stop", "delete_color_stop", "add_blur_stop",
                                       "set_blur_stop",     "move_blur_stop",  "delete_blur_stop"};
  if (std::none_of(std::begin(kKnown), std::end(kKnown), [&](const char* k) { return kind == k; }))
    return field_error(name, at + ".op",
                       "unknown op '" + kind +
                           "' (add_path, delete_path, reverse, duplicate, split, merge_joint, join, "
                           "add/set/move/delete_color_stop, add/set/move/delete_blur_stop)");
  const bool uses_path = kind != "add_path" && kind != "join";
  if (uses_path) {
    DC_TRY(p, integer_field(o, "path", name, at));
    op.path = *p;
  }
  if (kind == "add_path") {
    if (!o.contains("points")) return field_error(name, at + ".points", "missing (3m + 1 control points [x, y])");
    DC_TRY(pts, json_point_list(o["points"], name, at + ".points"));
    op.points = *pts;
    for (std::size_t i = 0; i < op.points.size(); ++i)
      if (std::fabs(op.points[i].x) > kMaxCoordinate || std::fabs(op.points[i].y) > kMaxCoordinate)
        return field_error(name, at + ".points[" + std::to_string(i) + "]", "outside ±10^6 pixels");
    DC_TRY(closed, bool_field(o, "closed", false, name, at));
    DC_TRY(smooth, bool_field(o, "smooth_close", false, name, at));
    DC_TRY(left, color_field(o, "left", name, at));
    DC_TRY(right, color_field(o, "right", name, at));
    op.closed = *closed;
    op.smooth_close = *smooth;
    op.left = *left;
    op.right = *right;
  } else if (kind == "delete_path" || kind == "reverse") {
  } else if (kind == "duplicate") {
    if (o.contains("offset")) {
      DC_TRY(off, json_point(o["offset"], name, at + ".offset"));
      op.offset = *off;
      if (std::fabs(op.offset.x) > kMaxCoordinate || std::fabs(op.offset.y) > kMaxCoordinate)
        return field_error(name, at + ".offset", "outside ±10^6 pixels");
    }
  } else if (kind == "split") {
    DC_TRY(s, integer_field(o, "segment", name, at));
    op.segment = *s;
    if (o.contains("t")) {
      DC_TRY(t, number_field(o, "t", name, at));
      op.t = *t;
    }
  } else if (kind == "merge_joint") {
    DC_TRY(j, integer_field(o, "joint", name, at));
    op.joint = *j;
  } else if (kind == "join") {
    DC_TRY(a, end_field(o, "a", name, at));
    DC_TRY(b, end_field(o, "b", name, at));
    op.a = *a;
    op.b = *b;
  } else if (kind == "add_color_stop" || kind == "set_color_stop" || kind == "move_color_stop" ||
             kind == "delete_color_stop") {
    DC_TRY(side, side_field(o, kind == "add_color_stop", name, at));
    op.side = *side;
    if (kind != "add_color_stop") {
      DC_TRY(i, integer_field(o, "index", name, at));
      op.index = *i;
    }
    if (kind == "add_color_stop" || kind == "move_color_stop") {
      DC_TRY(u, number_field(o, "u", name, at));
      op.u = *u;
    }
    if (kind == "add_color_stop" || kind == "set_color_stop") {
      DC_TRY(c, color_field(o, "color", name, at));
      op.color = *c;
    }
  } else if (kind == "add_blur_stop" || kind == "set_blur_stop" || kind == "move_blur_stop" || kind == "delete_blur_stop") {
    if (kind != "add_blur_stop") {
      DC_TRY(i, integer_field(o, "index", name, at));
      op.index = *i;
    }
    if (kind == "add_blur_stop" || kind == "move_blur_stop") {
      DC_TRY(u, number_field(o, "u", name, at));
      op.u = *u;
    }
    if (kind == "add_blur_stop" || kind == "set_blur_stop") {
      DC_TRY(s, number_field(o, "sigma", name, at));
      op.sigma = *s;
    }
  }
#undef DC_TRY
  return {};
}

}  // namespace

Result<std::vector<AuthoringOp>> parse_ops(const std::string& text, const std::string& name) {
  Result<json> parsed = parse_json_object(text, name, kOpsVersion);
  if (!parsed) return parsed.error();
  json& root = *parsed;
  if (!root.contains("ops") || !root["ops"].is_array()) return field_error(name, "ops", "expected a list of ops");
  std::vector<AuthoringOp> ops;
  for (std::size_t k = 0; k < root["ops"].size(); ++k) {
    const json& o = root["ops"][k];
    std::string at = "ops[" + std::to_string(k) + "]";
    if (!o.is_object() || !o.contains("op") || !o["op"].is_string())
      return field_error(name, at, "expected an object with \"op\": the operation's name");
    AuthoringOp op;
    op.op = o["op"].get<std::string>();
    at += " (" + op.op + ")";
    if (Status ok = read_op(o, name, at, op); !ok) return ok.error();
    ops.push_back(std::move(op));
  }
  return ops;
}

Result<std::vector<AuthoringOp>> read_ops(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_ops(text.str(), path);
}

Result<nlohmann::json> apply_ops(Document& doc, const std::vector<AuthoringOp>& ops, const std::string& name) {
  Document d = doc;
  json report = json::array();
  for (std::size_t k = 0; k < ops.size(); ++k) {
    const AuthoringOp& op = ops[k];
    const std::string at = name + ": ops[" + std::to_string(k) + "] (" + op.op + ")";
    const int count = int(d.paths.size());
    auto resolve = [count](int p) { return p < 0 ? count + p : p; };
    const int path = resolve(op.path);
    json r = {{"op", op.op}};
    if (op.op != "add_path" && op.op != "join") r["path"] = path;
    Status s;
    auto keep = [&](auto result, const char* key) {
      if (!result) {
        s = result.error();
      } else {
        r[key] = *result;
      }
    };
    if (op.op == "add_path") {
      keep(add_path(d, op.points, op.left, op.right, op.closed, op.smooth_close), "index");
      if (s) r["path"] = r["index"];
    } else if (op.op == "delete_path") {
      s = delete_path(d, path);
    } else if (op.op == "reverse") {
      s = reverse_path(d, path);
    } else if (op.op == "duplicate") {
      keep(duplicate_path(d, path, op.offset), "index");
    } else if (op.op == "split") {
      s = split_segment(d, path, op.segment, op.t);
    } else if (op.op == "merge_joint") {
      keep(merge_joint(d, path, op.joint), "fit_error_px");
    } else if (op.op == "join") {
      s = join_ends(d, PathEnd{resolve(op.a.path), op.a.at_end}, PathEnd{resolve(op.b.path), op.b.at_end});
    } else if (op.op == "add_color_stop") {
      keep(add_color_stop(d, path, op.side, op.u, op.color), "index");
    } else if (op.op == "set_color_stop") {
      s = set_color_stop(d, path, op.side, op.index, op.color);
    } else if (op.op == "move_color_stop") {
      keep(move_color_stop(d, path, op.side, op.index, op.u), "index");
    } else if (op.op == "delete_color_stop") {
      s = delete_color_stop(d, path, op.side, op.index);
    } else if (op.op == "add_blur_stop") {
      keep(add_blur_stop(d, path, op.u, op.sigma), "index");
    } else if (op.op == "set_blur_stop") {
      s = set_blur_stop(d, path, op.index, op.sigma);
    } else if (op.op == "move_blur_stop") {
      keep(move_blur_stop(d, path, op.index, op.u), "index");
    } else if (op.op == "delete_blur_stop") {
      s = delete_blur_stop(d, path, op.index);
    } else {
      s = Error{"unknown op"};
    }
    if (!s) return Error{at + ": " + s.error().message};
    report.push_back(r);
  }
  doc = std::move(d);
  return report;
}

}  // namespace dcshape
