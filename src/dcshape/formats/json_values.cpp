#include "dcshape/formats/json_values.h"

#include <cmath>

#include "dcshape/formats/json_depth.h"

namespace dcshape {

Result<nlohmann::json> parse_json_object(const std::string& text, const std::string& name, int version) {
  if (const std::size_t at = json_too_deep_at(text); at != std::string::npos)
    return Error{name + ": arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (at byte " +
                 std::to_string(at) + ")"};
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    return Error{name + ": not valid JSON (" + e.what() + ")"};
  }
  if (!root.is_object()) return Error{name + ": expected a JSON object at the top level"};
  const std::string v = std::to_string(version);
  if (!root.contains("version")) return Error{name + ": version: missing (expected " + v + ")"};
  if (!root["version"].is_number_integer() || root["version"].get<long long>() != version)
    return Error{name + ": version: expected " + v + ", found " + root["version"].dump()};
  return root;
}

Error field_error(const std::string& name, const std::string& where, const std::string& what) {
  return Error{name + ": " + where + ": " + what};
}

Result<double> json_number(const nlohmann::json& j, const std::string& name, const std::string& where) {
  if (!j.is_number()) return field_error(name, where, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) return field_error(name, where, "not a finite number");
  return v;
}

Result<Vec2> json_point(const nlohmann::json& j, const std::string& name, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    return field_error(name, where, "expected [x, y] numbers");
  const Vec2 p{j[0].get<double>(), j[1].get<double>()};
  if (!is_finite(p)) return field_error(name, where, "not finite numbers");
  return p;
}

Result<std::vector<Vec2>> json_point_list(const nlohmann::json& j, const std::string& name, const std::string& where) {
  if (!j.is_array()) return field_error(name, where, "expected a list of [x, y] points");
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    Result<Vec2> p = json_point(j[i], name, where + "[" + std::to_string(i) + "]");
    if (!p) return p.error();
    out.push_back(*p);
  }
  return out;
}

nlohmann::json json_pair(Vec2 p) { return nlohmann::json::array({p.x, p.y}); }

}  // namespace dcshape
