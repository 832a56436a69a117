#include "dcshape/util/text.h"

#include <cctype>

namespace dcshape {

std::string trim_spaces(std::string_view text) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  return std::string(text.substr(a, b - a));
}

}  // namespace dcshape
