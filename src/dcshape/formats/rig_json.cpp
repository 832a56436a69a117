#include "dcshape/formats/rig_json.h"

#include <algorithm>
#include <cmath>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/json_depth.h"

namespace dcshape {

namespace {

using nlohmann::json;

Error bad(const std::string& name, const std::string& where, const std::string& what) {
  return Error{name + ": " + where + ": " + what};
}

Result<double> number(const json& j, const std::string& name, const std::string& where) {
  if (!j.is_number()) return bad(name, where, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) return bad(name, where, "not a finite number");
  return v;
}

Result<Vec2> point(const json& j, const std::string& name, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    return bad(name, where, "expected [x, y] numbers");
  const Vec2 p{j[0].get<double>(), j[1].get<double>()};
  if (!is_finite(p)) return bad(name, where, "not finite numbers");
  return p;
}

Result<std::vector<Vec2>> point_list(const json& j, const std::string& name, const std::string& where) {
  if (!j.is_array()) return bad(name, where, "expected a list of [x, y] points");
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    Result<Vec2> p = point(j[i], name, where + "[" + std::to_string(i) + "]");
    if (!p) return p.error();
    out.push_back(*p);
  }
  return out;
}

json to_json(Vec2 p) { return json::array({p.x, p.y}); }

}  // namespace

Result<Rig> parse_rig(const std::string& text, const std::string& name) {
  if (const std::size_t at = json_too_deep_at(text); at != std::string::npos) {
    return Error{name + ": arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) +
                 " levels (at byte " + std::to_string(at) + "); a rig needs 4"};
  }
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    return Error{name + ": not valid JSON (" + e.what() + ")"};
  }
  if (!root.is_object()) return Error{name + ": expected a JSON object at the top level"};
  if (!root.contains("version")) return Error{name + ": version: missing (expected 1)"};
  if (!root["version"].is_number_integer() || root["version"].get<long long>() != kRigVersion)
    return Error{name + ": version: expected 1, found " + root["version"].dump()};
  Rig rig;
  if (root.contains("handles") && !root["handles"].is_null()) {
    const json& hs = root["handles"];
    if (!hs.is_array()) return bad(name, "handles", "expected a list");
    for (std::size_t i = 0; i < hs.size(); ++i) {
      const std::string at = "handles[" + std::to_string(i) + "]";
      const json& h = hs[i];
      if (!h.is_object()) return bad(name, at, "expected an object");
      if (!h.contains("rest")) return bad(name, at + ".rest", "missing");
      PointHandle ph;
      Result<Vec2> rest = point(h["rest"], name, at + ".rest");
      if (!rest) return rest.error();
      ph.rest = *rest;
      if (h.contains("translate")) {
        Result<Vec2> t = point(h["translate"], name, at + ".translate");
        if (!t) return t.error();
        ph.translate = *t;
      }
      if (h.contains("rotate")) {
        Result<double> r = number(h["rotate"], name, at + ".rotate");
        if (!r) return r.error();
        ph.rotate_deg = *r;
      }
      if (h.contains("scale")) {
        Result<double> s = number(h["scale"], name, at + ".scale");
        if (!s) return s.error();
        ph.scale = *s;
      }
      if (h.contains("pin")) {
        if (!h["pin"].is_boolean()) return bad(name, at + ".pin", "expected true or false");
        ph.pin = h["pin"].get<bool>();
      }
      if (ph.pin && (ph.translate != Vec2{0, 0} || ph.rotate_deg != 0.0 || ph.scale != 1.0))
        return bad(name, at, "a pin cannot move (translate [0, 0], rotate 0 and scale 1, or \"pin\": false)");
      rig.handles.push_back(ph);
    }
  }
  if (root.contains("region") && !root["region"].is_null()) {
    const json& r = root["region"];
    if (!r.is_array()) return bad(name, "region", "expected a list of path indices");
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::string at = "region[" + std::to_string(i) + "]";
      if (!r[i].is_number_integer() || r[i].get<long long>() < 0 || r[i].get<long long>() > (1LL << 30))
        return bad(name, at, "expected a path index (an integer from 0), found " + r[i].dump());
      rig.region.push_back(int(r[i].get<long long>()));
    }
    std::sort(rig.region.begin(), rig.region.end());
    rig.region.erase(std::unique(rig.region.begin(), rig.region.end()), rig.region.end());
  }
  if (root.contains("cage") && !root["cage"].is_null()) {
    const json& c = root["cage"];
    if (!c.is_object()) return bad(name, "cage", "expected an object with \"rest\" (and \"target\")");
    if (c.contains("rest")) {
      Result<std::vector<Vec2>> r = point_list(c["rest"], name, "cage.rest");
      if (!r) return r.error();
      rig.cage.rest = *r;
    }
    if (c.contains("target")) {
      Result<std::vector<Vec2>> t = point_list(c["target"], name, "cage.target");
      if (!t) return t.error();
      if (!t->empty() && t->size() != rig.cage.rest.size())
        return bad(name, "cage.target", "has " + std::to_string(t->size()) + " points, cage.rest has " +
                                            std::to_string(rig.cage.rest.size()));
      rig.cage.target = *t;
    }
  }
  rig.extra = std::move(root);
  return rig;
}

Result<Rig> read_rig(const std::string& path) {
  Result<std::string> text = read_file(path, std::size_t(1) << 28);
  if (!text) return text.error();
  return parse_rig(*text, path);
}

std::string write_rig(const Rig& rig) {
  json root = rig.extra.is_object() ? rig.extra : json::object();
  root["version"] = kRigVersion;
  json hs = json::array();
  for (std::size_t i = 0; i < rig.handles.size(); ++i) {
    const PointHandle& h = rig.handles[i];
    // Keep unknown fields of each handle object that was read.
    json o = json::object();
    if (root.contains("handles") && root["handles"].is_array() && i < root["handles"].size() &&
        root["handles"][i].is_object())
      o = root["handles"][i];
    o["rest"] = to_json(h.rest);
    o["translate"] = to_json(h.translate);
    o["rotate"] = h.rotate_deg;
    o["scale"] = h.scale;
    if (h.pin)
      o["pin"] = true;
    else
      o.erase("pin");
    hs.push_back(std::move(o));
  }
  root["handles"] = std::move(hs);
  if (!rig.region.empty())
    root["region"] = rig.region;
  else
    root.erase("region");
  if (rig.has_cage()) {
    json c = root.contains("cage") && root["cage"].is_object() ? root["cage"] : json::object();
    json r = json::array(), t = json::array();
    for (Vec2 p : rig.cage.rest) r.push_back(to_json(p));
    for (Vec2 p : rig.cage.target) t.push_back(to_json(p));
    c["rest"] = std::move(r);
    c["target"] = std::move(t);
    root["cage"] = std::move(c);
  } else {
    root.erase("cage");
  }
  return root.dump(2) + "\n";
}

}  // namespace dcshape
