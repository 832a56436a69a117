#include "dcshape/formats/animation_json.h"

#include <cmath>
#include <filesystem>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/json_depth.h"
#include "dcshape/formats/json_values.h"
#include "dcshape/formats/rig_json.h"

namespace dcshape {

namespace {

using nlohmann::json;

Result<Interpolation> interpolation(const json& j, const std::string& name, const std::string& where) {
  const std::string s = j.is_string() ? j.get<std::string>() : "";
  if (s == "constant") return Interpolation::kConstant;
  if (s == "linear") return Interpolation::kLinear;
  if (s == "smooth") return Interpolation::kSmooth;
  return field_error(name, where, "expected \"constant\", \"linear\" or \"smooth\", found " + j.dump());
}

Result<HandlePose> handle_pose(const json& h, const std::string& name, const std::string& at) {
  if (!h.is_object()) return field_error(name, at, "expected an object with translate, rotate and scale");
  HandlePose p;
  if (h.contains("translate")) {
    Result<Vec2> t = json_point(h["translate"], name, at + ".translate");
    if (!t) return t.error();
    p.translate = *t;
  }
  if (h.contains("rotate")) {
    Result<double> r = json_number(h["rotate"], name, at + ".rotate");
    if (!r) return r.error();
    p.rotate_deg = *r;
  }
  if (h.contains("scale")) {
    Result<double> s = json_number(h["scale"], name, at + ".scale");
    if (!s) return s.error();
    if (!(*s > 0)) return field_error(name, at + ".scale", "must be > 0 (it is interpolated geometrically)");
    if (!(*s >= 1e-6 && *s <= 1e6)) return field_error(name, at + ".scale", "must be in [10^-6, 10^6]");
    p.scale = *s;
  }
  return p;
}

}  // namespace

Result<Animation> parse_animation(const std::string& text, const std::string& name, const std::string& folder) {
  Result<json> parsed = parse_json_object(text, name, kAnimationVersion);
  if (!parsed) return parsed.error();
  json& root = *parsed;
  Animation a;
  if (!root.contains("document") || !root["document"].is_string() || root["document"].get<std::string>().empty())
    return field_error(name, "document", "expected the document's file name");
  a.document = root["document"].get<std::string>();
  if (!root.contains("rig")) return field_error(name, "rig", "missing (a rig file's name, or a rig object)");
  if (root["rig"].is_string()) {
    a.rig_file = root["rig"].get<std::string>();
    const std::filesystem::path p = std::filesystem::path(folder) / a.rig_file;
    Result<Rig> r = read_rig(p.string());
    if (!r) return Error{name + ": rig: " + r.error().message};
    a.rig = std::move(*r);
  } else if (root["rig"].is_object()) {
    Result<Rig> r = parse_rig(root["rig"].dump(), name + ": rig");
    if (!r) return r.error();
    a.rig = std::move(*r);
  } else {
    return field_error(name, "rig", "expected a rig file's name or a rig object");
  }
  if (root.contains("fps")) {
    Result<double> f = json_number(root["fps"], name, "fps");
    if (!f) return f.error();
    if (!(*f > 0 && *f <= 1000)) return field_error(name, "fps", "must be in (0, 1000]");
    a.fps = *f;
  }
  if (root.contains("duration")) {
    Result<double> d = json_number(root["duration"], name, "duration");
    if (!d) return d.error();
    if (!(*d >= 0 && *d <= 1e6)) return field_error(name, "duration", "must be in [0, 10^6] seconds");
    a.duration = *d;
  }
  if (!root.contains("keys") || !root["keys"].is_array() || root["keys"].empty())
    return field_error(name, "keys", "expected a list of at least one key");
  const std::size_t nh = a.rig.handles.size(), nc = a.rig.cage.rest.size();
  for (std::size_t i = 0; i < root["keys"].size(); ++i) {
    const json& k = root["keys"][i];
    const std::string at = "keys[" + std::to_string(i) + "]";
    if (!k.is_object()) return field_error(name, at, "expected an object");
    Keyframe key;
    key.extra = k;
    if (!k.contains("time")) return field_error(name, at + ".time", "missing");
    Result<double> t = json_number(k["time"], name, at + ".time");
    if (!t) return t.error();
    if (!(*t >= 0)) return field_error(name, at + ".time", "must be ≥ 0 seconds");
    if (!a.keys.empty() && !(*t > a.keys.back().time))
      return field_error(name, at + ".time", "must be later than the key before (" + std::to_string(a.keys.back().time) + " s)");
    key.time = *t;
    if (k.contains("interpolation")) {
      Result<Interpolation> ip = interpolation(k["interpolation"], name, at + ".interpolation");
      if (!ip) return ip.error();
      key.interpolation = *ip;
    }
    const json none = json::array();
    const json& hs = k.contains("handles") ? k["handles"] : none;
    if (!hs.is_array() || hs.size() != nh)
      return field_error(name, at + ".handles", "expected " + std::to_string(nh) + " handle poses (the rig's point handles), found " +
                                            (hs.is_array() ? std::to_string(hs.size()) : hs.dump()));
    for (std::size_t h = 0; h < nh; ++h) {
      Result<HandlePose> p = handle_pose(hs[h], name, at + ".handles[" + std::to_string(h) + "]");
      if (!p) return p.error();
      key.handles.push_back(*p);
    }
    const json& cs = k.contains("cage") ? k["cage"] : none;
    if (!cs.is_array() || cs.size() != nc)
      return field_error(name, at + ".cage", "expected " + std::to_string(nc) + " cage vertex translates (the rig's cage), found " +
                                         (cs.is_array() ? std::to_string(cs.size()) : cs.dump()));
    for (std::size_t v = 0; v < nc; ++v) {
      Result<Vec2> d = json_point(cs[v], name, at + ".cage[" + std::to_string(v) + "]");
      if (!d) return d.error();
      key.cage.push_back(*d);
    }
    a.keys.push_back(std::move(key));
  }
  if (a.length() * a.fps >= double(kMaxAnimationFrames))
    return field_error(name, a.duration > 0 ? "duration" : "keys", "the animation would have more than " +
                                                                     std::to_string(kMaxAnimationFrames) +
                                                                     " frames at " + std::to_string(a.fps) + " fps");
  a.extra = std::move(root);
  return a;
}

Result<Animation> read_animation(const std::string& path) {
  Result<std::string> text = read_file(path, std::size_t(1) << 28);
  if (!text) return text.error();
  return parse_animation(*text, path, std::filesystem::path(path).parent_path().string());
}

std::string write_animation(const Animation& a) {
  json root = a.extra.is_object() ? a.extra : json::object();
  root["version"] = kAnimationVersion;
  root["document"] = a.document;
  if (!a.rig_file.empty()) {
    root["rig"] = a.rig_file;
  } else {
    root["rig"] = json::parse(write_rig(a.rig));
  }
  root["fps"] = a.fps;
  root["duration"] = a.duration;
  json keys = json::array();
  for (std::size_t i = 0; i < a.keys.size(); ++i) {
    const Keyframe& k = a.keys[i];
    json o = k.extra.is_object() ? k.extra : json::object();  // its unknown fields, wherever it moved
    o["time"] = k.time;
    o["interpolation"] = to_string(k.interpolation);
    const json old_handles = o.contains("handles") && o["handles"].is_array() ? o["handles"] : json::array();
    json hs = json::array();
    for (std::size_t h = 0; h < k.handles.size(); ++h) {
      json ho = h < old_handles.size() && old_handles[h].is_object() ? old_handles[h] : json::object();
      ho["translate"] = json_pair(k.handles[h].translate);
      ho["rotate"] = k.handles[h].rotate_deg;
      ho["scale"] = k.handles[h].scale;
      hs.push_back(std::move(ho));
    }
    o["handles"] = std::move(hs);
    json cs = json::array();
    for (Vec2 d : k.cage) cs.push_back(json_pair(d));
    o["cage"] = std::move(cs);
    keys.push_back(std::move(o));
  }
  root["keys"] = std::move(keys);
  return root.dump(2) + "\n";
}

}  // namespace dcshape
