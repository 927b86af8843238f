#pragma once
// The shortest text that reads back as the same double ("-4.2e-08", "262000"), for messages that
// show the value given: std::to_string's fixed six decimals print -4.2e-08 as "-0.000000".
#include <charconv>
#include <string>

namespace reentry {

inline std::string number_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace reentry
