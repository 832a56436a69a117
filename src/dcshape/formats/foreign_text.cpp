// The shared pieces of the .dvg and .mvg readers and writers.
#include "dcshape/formats/foreign_text.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace dcshape {

Decimal parse_decimal(std::string_view s) {
  Decimal out;
  // std::from_chars takes "inf", "nan" and hexadecimal-free forms, but no '+': check the
  // characters first, so that only plain decimals pass.
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t digits_from = i;
  bool digit = false;
  while (i < s.size() && ((s[i] >= '0' && s[i] <= '9') || s[i] == '.')) {
    digit |= s[i] != '.';
    ++i;
  }
  if (!digit) {
    out.problem = "is not a number";
    return out;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t exp_from = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    if (i == exp_from) {
      out.problem = "is not a number";
      return out;
    }
  }
  if (i != s.size()) {
    out.problem = "is not a number";
    return out;
  }
  std::string_view body = s;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);
  (void)digits_from;
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), out.value);
  if (ec == std::errc::result_out_of_range) {
    out.problem = "is out of range";
  } else if (ec != std::errc() || end != body.data() + body.size()) {
    out.problem = "is not a number";  // e.g. "1.2.3"
  } else if (!std::isfinite(out.value)) {
    out.problem = "is not a finite number";
  }
  return out;
}

void print_shortest(std::string& out, double v) {
  char buf[32];
  std::to_chars_result r;
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v));
  } else {
    r = std::to_chars(buf, buf + sizeof buf, v);
  }
  out.append(buf, r.ptr);
}

std::string number_string(double v) {
  std::string s;
  print_shortest(s, v);
  return s;
}

void print_digits(std::string& out, double v, int digits) {
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    print_shortest(out, v);
    return;
  }
  char buf[48];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  // Shorter still when the shortest exact form is shorter (0.1 rather than 0.100000000000000).
  std::string shortest;
  print_shortest(shortest, v);
  const std::string_view fixed(buf, static_cast<std::size_t>(r.ptr - buf));
  out.append(shortest.size() <= fixed.size() ? std::string_view(shortest) : fixed);
}

double channel_from_unit(double v) {
  const double c = v * 255.0;
  const double rounded = std::round(c);
  return std::abs(c - rounded) <= 1e-9 ? rounded : c;
}

std::string at_line(const std::string& name, int line, const std::string& what) {
  return line > 0 ? name + ":" + std::to_string(line) + ": " + what : name + ": " + what;
}

std::string quote_token(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out(1, '\'');
  out.append(s.substr(0, kMax));
  out.append(s.size() > kMax ? "...'" : "'");
  return out;
}

}  // namespace dcshape
