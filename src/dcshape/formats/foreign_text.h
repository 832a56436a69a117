// What the readers and writers of the foreign text formats (.dvg, .mvg) share: the result types,
// strict number parsing, number printing, and the 0..1 ↔ 0..255 colour scale.
//
// Index: ForeignDocument · ForeignText · parse_decimal · print_shortest / print_digits ·
// channel_from_unit / channel_to_unit.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dcshape/model/document.h"

namespace dcshape {

/// A document read from a foreign format, with what was not read.
struct ForeignDocument {
  Document document;                  ///< junctions empty (found from the geometry on load)
  std::vector<std::string> warnings;  ///< one sentence each, starting with the file name
};

/// A document written in a foreign format, with what the format could not hold.
struct ForeignText {
  std::string text;
  std::vector<std::string> lost;  ///< one sentence each ("mvg has no blur: ...")
};

/// A decimal number: the whole of `token` (no spaces) is an optional sign, digits with an
/// optional point, an optional exponent. Hexadecimal, "inf", "nan", an empty token and values out
/// of double's range fail: `problem` is then a phrase for the message ("is not a number").
struct Decimal {
  double value = 0.0;
  const char* problem = nullptr;  ///< nullptr when the token is a finite number
};
Decimal parse_decimal(std::string_view token);

/// The shortest text that reads back as exactly `v` (whole numbers as integers, no exponent).
void print_shortest(std::string& out, double v);
/// print_shortest as a string.
std::string number_string(double v);
/// `v` to `digits` significant digits, trailing zeros dropped ("0.25", "1e-05"): what a writer
/// uses when the value went through a scaling that cost an ulp (x·W/W).
void print_digits(std::string& out, double v, int digits);

/// A colour channel of 0..1 as dcshape's 0..255, snapped to a whole number within 1e-9 so that
/// c/255·255 gives c back.
double channel_from_unit(double v);
/// dcshape's 0..255 as 0..1.
inline double channel_to_unit(double c) { return c / 255.0; }

/// "name:LINE: what".
std::string at_line(const std::string& name, int line, const std::string& what);

/// `text` quoted for a message, at most 40 characters.
std::string quote_token(std::string_view text);

}  // namespace dcshape
