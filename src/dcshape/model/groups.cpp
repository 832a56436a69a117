#include "dcshape/model/groups.h"

#include <algorithm>

#include "dcshape/util/text.h"

namespace dcshape {

namespace {

void add_unique(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

}  // namespace

std::vector<std::string> split_groups(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = trim_spaces(text.substr(start, comma - start));
    if (!name.empty()) add_unique(out, name);
    start = comma + 1;
  }
  return out;
}

std::string join_groups(const std::vector<std::string>& groups) {
  std::string out;
  for (const std::string& g : groups) {
    if (!out.empty()) out += ',';
    out += g;
  }
  return out;
}

std::vector<std::string> group_names(const Document& doc) {
  std::vector<std::string> out;
  for (const Path& p : doc.paths)
    for (const std::string& g : p.groups) add_unique(out, g);
  return out;
}

Selection group_paths(const Document& doc, const std::string& name) {
  Selection out;
  for (std::size_t p = 0; p < doc.paths.size(); ++p) {
    const auto& g = doc.paths[p].groups;
    if (std::find(g.begin(), g.end(), name) != g.end()) out.push_back(int(p));
  }
  return out;
}

Status add_to_group(Document& doc, const Selection& selection, const std::string& name) {
  const std::string n = trim_spaces(name);
  if (n.empty()) return Error{"group: a group needs a name"};
  if (n.find(',') != std::string::npos) return Error{"group: '" + n + "': a group name cannot contain a comma"};
  for (int p : selection)
    if (p < 0 || std::size_t(p) >= doc.paths.size())
      return Error{"group: path " + std::to_string(p) + " does not exist (the document has " +
                   std::to_string(doc.paths.size()) + " paths)"};
  for (int p : selection) add_unique(doc.paths[std::size_t(p)].groups, n);
  return {};
}

void remove_from_group(Document& doc, const Selection& selection, const std::string& name) {
  const std::string n = trim_spaces(name);
  for (int p : selection) {
    if (p < 0 || std::size_t(p) >= doc.paths.size()) continue;
    auto& g = doc.paths[std::size_t(p)].groups;
    g.erase(std::remove(g.begin(), g.end(), n), g.end());
  }
}

}  // namespace dcshape
