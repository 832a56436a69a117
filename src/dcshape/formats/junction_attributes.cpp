#include "dcshape/formats/junction_attributes.h"

#include <algorithm>
#include <charconv>
#include <map>

namespace dcshape {

namespace {

constexpr const char* kStart = "dcshape_start";
constexpr const char* kEnd = "dcshape_end";
constexpr const char* kStartPair = "dcshape_start_pair";
constexpr const char* kEndPair = "dcshape_end_pair";
constexpr const char* kJoints = "dcshape_joints";

bool to_int(const std::string& s, long long& out) {
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end && !s.empty();
}

}  // namespace

bool is_junction_attribute(std::string_view name) {
  return name == kStart || name == kEnd || name == kStartPair || name == kEndPair || name == kJoints;
}

std::vector<std::vector<KeptAttribute>> curve_junction_attributes(const Document& doc, const JunctionStructure& s) {
  std::vector<std::vector<KeptAttribute>> out(doc.paths.size());
  int pair = 0;
  for (std::size_t j = 0; j < s.junctions.size(); ++j) {
    const JunctionStructure::Meeting& m = s.junctions[j];
    for (const PathEnd& e : m.ends)
      if (e.path >= 0 && std::size_t(e.path) < out.size())
        out[std::size_t(e.path)].emplace_back(e.at_end ? kEnd : kStart, std::to_string(j));
    for (const auto& [a, b] : m.smooth_pairs) {
      for (int k : {a, b}) {
        const PathEnd& e = m.ends[std::size_t(k)];
        out[std::size_t(e.path)].emplace_back(e.at_end ? kEndPair : kStartPair, std::to_string(pair));
      }
      ++pair;
    }
  }
  std::vector<std::string> joints(doc.paths.size());
  for (const Joint& jt : s.joints)
    if (jt.path >= 0 && std::size_t(jt.path) < joints.size()) joints[std::size_t(jt.path)] += jt.smooth ? '1' : '0';
  for (std::size_t p = 0; p < doc.paths.size(); ++p)
    if (!joints[p].empty()) out[p].emplace_back(kJoints, joints[p]);
  return out;
}

Result<std::optional<JunctionStructure>> take_junction_structure(Document& doc) {
  bool stored = false;
  std::erase_if(doc.kept_attributes, [&](const KeptAttribute& a) {
    if (a.first != kJunctionsAttribute) return false;
    stored = a.second == "1";
    return true;
  });
  struct Ends {
    std::map<long long, std::vector<PathEnd>> junction;
    std::map<long long, std::vector<PathEnd>> pair;
  } ends;
  JunctionStructure s;
  std::optional<Error> error;
  for (std::size_t p = 0; p < doc.paths.size(); ++p) {
    Path& path = doc.paths[p];
    const std::string curve = "curve " + std::to_string(p + 1) + ": ";
    std::string joints;
    bool has_joints = false;
    for (const KeptAttribute& a : path.kept_attributes) {
      if (!is_junction_attribute(a.first) || error) continue;
      long long v = 0;
      if (a.first == kJoints) {
        joints = a.second;
        has_joints = true;
        if (!std::all_of(joints.begin(), joints.end(), [](char c) { return c == '0' || c == '1'; }))
          error = Error{curve + kJoints + ": expected digits 0 and 1, got '" + a.second + "'"};
      } else if (!to_int(a.second, v)) {
        error = Error{curve + a.first + ": expected an integer, got '" + a.second + "'"};
      } else {
        const PathEnd e{int(p), a.first == kEnd || a.first == kEndPair};
        (a.first == kStart || a.first == kEnd ? ends.junction : ends.pair)[v].push_back(e);
      }
    }
    std::erase_if(path.kept_attributes, [](const KeptAttribute& a) { return is_junction_attribute(a.first); });
    if (!stored || error) continue;
    const int inner = std::max(0, path.segment_count() - 1);
    if (inner > 0 && (!has_joints || int(joints.size()) != inner)) {
      error = Error{curve + kJoints + ": expected " + std::to_string(inner) + " digits (one per joint), got '" +
                    joints + "'"};
      continue;
    }
    for (int i = 1; i <= inner; ++i) s.joints.push_back(Joint{int(p), i, joints[std::size_t(i - 1)] == '1'});
  }
  if (error) return *error;
  if (!stored) return std::optional<JunctionStructure>{};
  auto less = [](const PathEnd& a, const PathEnd& b) { return std::tie(a.path, a.at_end) < std::tie(b.path, b.at_end); };
  std::map<std::pair<int, bool>, int> junction_of;  // end → index into s.junctions
  for (auto& [id, list] : ends.junction) {
    std::sort(list.begin(), list.end(), less);
    for (const PathEnd& e : list) junction_of[{e.path, e.at_end}] = int(s.junctions.size());
    s.junctions.push_back({list, {}});
  }
  for (const auto& [id, list] : ends.pair) {
    if (list.size() != 2)
      return Error{std::string(kStartPair) + " / " + kEndPair + " " + std::to_string(id) + ": " +
                   std::to_string(list.size()) + " ends, a smooth pair has two"};
    auto a = junction_of.find({list[0].path, list[0].at_end}), b = junction_of.find({list[1].path, list[1].at_end});
    if (a == junction_of.end() || b == junction_of.end() || a->second != b->second)
      return Error{"smooth pair " + std::to_string(id) + ": its ends are not in one junction"};
    JunctionStructure::Meeting& m = s.junctions[std::size_t(a->second)];
    auto index = [&](const PathEnd& e) { return int(std::find(m.ends.begin(), m.ends.end(), e) - m.ends.begin()); };
    std::pair<int, int> pr{index(list[0]), index(list[1])};
    if (pr.first > pr.second) std::swap(pr.first, pr.second);
    m.smooth_pairs.push_back(pr);
  }
  for (JunctionStructure::Meeting& m : s.junctions) std::sort(m.smooth_pairs.begin(), m.smooth_pairs.end());
  return std::optional<JunctionStructure>{std::move(s)};
}

}  // namespace dcshape
