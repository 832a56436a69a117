#include "dcshape/formats/rig_json.h"

#include <algorithm>
#include <cmath>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/json_depth.h"
#include "dcshape/formats/json_values.h"

namespace dcshape {

using nlohmann::json;

Result<Rig> parse_rig(const std::string& text, const std::string& name) {
  Result<json> parsed = parse_json_object(text, name, kRigVersion);
  if (!parsed) return parsed.error();
  json& root = *parsed;
  Rig rig;
  if (root.contains("handles") && !root["handles"].is_null()) {
    const json& hs = root["handles"];
    if (!hs.is_array()) return field_error(name, "handles", "expected a list");
    for (std::size_t i = 0; i < hs.size(); ++i) {
      const std::string at = "handles[" + std::to_string(i) + "]";
      const json& h = hs[i];
      if (!h.is_object()) return field_error(name, at, "expected an object");
      if (!h.contains("rest")) return field_error(name, at + ".rest", "missing");
      PointHandle ph;
      Result<Vec2> rest = json_point(h["rest"], name, at + ".rest");
      if (!rest) return rest.error();
      ph.rest = *rest;
      if (h.contains("translate")) {
        Result<Vec2> t = json_point(h["translate"], name, at + ".translate");
        if (!t) return t.error();
        ph.translate = *t;
      }
      if (h.contains("rotate")) {
        Result<double> r = json_number(h["rotate"], name, at + ".rotate");
        if (!r) return r.error();
        ph.rotate_deg = *r;
      }
      if (h.contains("scale")) {
        Result<double> s = json_number(h["scale"], name, at + ".scale");
        if (!s) return s.error();
        ph.scale = *s;
      }
      if (h.contains("pin")) {
        if (!h["pin"].is_boolean()) return field_error(name, at + ".pin", "expected true or false");
        ph.pin = h["pin"].get<bool>();
      }
      if (ph.pin && (ph.translate != Vec2{0, 0} || ph.rotate_deg != 0.0 || ph.scale != 1.0))
        return field_error(name, at, "a pin cannot move (translate [0, 0], rotate 0 and scale 1, or \"pin\": false)");
      rig.handles.push_back(ph);
    }
  }
  if (root.contains("region") && !root["region"].is_null()) {
    const json& r = root["region"];
    if (!r.is_array()) return field_error(name, "region", "expected a list of path indices");
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::string at = "region[" + std::to_string(i) + "]";
      if (!r[i].is_number_integer() || r[i].get<long long>() < 0 || r[i].get<long long>() > (1LL << 30))
        return field_error(name, at, "expected a path index (an integer from 0), found " + r[i].dump());
      rig.region.push_back(int(r[i].get<long long>()));
    }
    std::sort(rig.region.begin(), rig.region.end());
    rig.region.erase(std::unique(rig.region.begin(), rig.region.end()), rig.region.end());
  }
  if (root.contains("cage") && !root["cage"].is_null()) {
    const json& c = root["cage"];
    if (!c.is_object()) return field_error(name, "cage", "expected an object with \"rest\" (and \"target\")");
    if (c.contains("rest")) {
      Result<std::vector<Vec2>> r = json_point_list(c["rest"], name, "cage.rest");
      if (!r) return r.error();
      rig.cage.rest = *r;
    }
    if (c.contains("target")) {
      Result<std::vector<Vec2>> t = json_point_list(c["target"], name, "cage.target");
      if (!t) return t.error();
      if (!t->empty() && t->size() != rig.cage.rest.size())
        return field_error(name, "cage.target", "has " + std::to_string(t->size()) + " points, cage.rest has " +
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
    o["rest"] = json_pair(h.rest);
    o["translate"] = json_pair(h.translate);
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
    for (Vec2 p : rig.cage.rest) r.push_back(json_pair(p));
    for (Vec2 p : rig.cage.target) t.push_back(json_pair(p));
    c["rest"] = std::move(r);
    c["target"] = std::move(t);
    root["cage"] = std::move(c);
  } else {
    root.erase("cage");
  }
  return root.dump(2) + "\n";
}

}  // namespace dcshape
