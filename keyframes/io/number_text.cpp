#include "keyframes/io/number_text.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace sg {

namespace {

std::string checked(char* begin, std::to_chars_result result) {
  // 64 characters hold any double in any of the formats used here, so this cannot fail.
  return result.ec == std::errc{} ? std::string(begin, result.ptr) : std::string("?");
}

}  // namespace

std::string shortest_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  return checked(buffer, std::to_chars(buffer, buffer + sizeof buffer, x));
}

std::string rounded_text(double x, int decimals) {
  if (!std::isfinite(x) || std::fabs(x) >= 1e15) return shortest_text(x);
  char buffer[64];
  std::string text = checked(
      buffer, std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, decimals));
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text.erase(0, 1);  // a tiny negative value rounded to zero
  return text;
}

}  // namespace sg
