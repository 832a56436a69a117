#include "dcshape/model/selection.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <numeric>

#include "dcshape/model/junctions.h"
#include "dcshape/util/text.h"

namespace dcshape {

namespace {

// A non-negative decimal index (at most 9 digits), or −1.
long long index_of(const std::string& s) {
  if (s.empty() || s.size() > 9) return -1;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  return std::atoll(s.c_str());
}

}  // namespace

Result<Selection> parse_selection(const std::string& text, int path_count, const std::string& what) {
  Selection out;
  if (trim_spaces(text).empty()) return Error{what + ": no paths given (expected indices such as 0,3-7)"};
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string entry = trim_spaces(text.substr(start, comma - start));
    start = comma + 1;
    if (entry.empty()) return Error{what + ": an empty entry in '" + text + "' (expected indices such as 0,3-7)"};
    long long a = -1, b = -1;
    // A dash after the first character is a range (a leading one would be a negative index).
    const std::size_t dash = entry.find('-', 1);
    if (dash == std::string::npos) {
      a = b = index_of(entry);
    } else {
      a = index_of(trim_spaces(entry.substr(0, dash)));
      b = index_of(trim_spaces(entry.substr(dash + 1)));
    }
    if (a < 0 || b < 0)
      return Error{what + ": '" + entry + "' is not a path index or a range A-B (indices are whole numbers from 0)"};
    if (a > b) return Error{what + ": the range '" + entry + "' runs backwards"};
    if (path_count > 0 && b >= path_count)
      return Error{what + ": '" + entry + "' is not a path: the document has " + std::to_string(path_count) +
                   " paths, numbered from 0"};
    if (b - a > 10'000'000) return Error{what + ": the range '" + entry + "' is too long"};
    for (long long i = a; i <= b; ++i) out.push_back(int(i));
    if (comma >= text.size()) break;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string format_selection(const Selection& selection) {
  std::string out;
  for (std::size_t i = 0; i < selection.size();) {
    std::size_t j = i;
    while (j + 1 < selection.size() && selection[j + 1] == selection[j] + 1) ++j;
    if (!out.empty()) out += ',';
    if (j >= i + 2) {
      out += std::to_string(selection[i]) + "-" + std::to_string(selection[j]);
      i = j + 1;
    } else {
      out += std::to_string(selection[i]);
      ++i;
    }
  }
  return out;
}

Selection connected_paths(const Document& doc, const Selection& selection) {
  const int n = int(doc.paths.size());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    return x;
  };
  for (const Junction& j : topology_of(doc).junctions)
    for (std::size_t k = 1; k < j.ends.size(); ++k) {
      const int a = find(j.ends[0].path), b = find(j.ends[k].path);
      if (a != b) parent[std::size_t(a)] = b;
    }
  std::vector<unsigned char> wanted(static_cast<std::size_t>(n), 0);
  for (int p : selection)
    if (p >= 0 && p < n) wanted[std::size_t(find(p))] = 1;
  Selection out;
  for (int p = 0; p < n; ++p)
    if (wanted[std::size_t(find(p))]) out.push_back(p);
  return out;
}

Selection invert_selection(const Selection& selection, int path_count) {
  Selection out;
  std::size_t k = 0;
  for (int p = 0; p < path_count; ++p) {
    while (k < selection.size() && selection[k] < p) ++k;
    if (k < selection.size() && selection[k] == p) continue;
    out.push_back(p);
  }
  return out;
}

}  // namespace dcshape
