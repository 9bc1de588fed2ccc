// Numbers as text for messages and files, independent of the C locale (a German locale must
// not turn 1.5 into "1,5" in an error message).
#pragma once

#include <string>

namespace sg {

// Shortest text that reads back as exactly x ("0.1", "-45", "1e-07"); "nan"/"inf"/"-inf" for
// non-finite values.
std::string shortest_text(double x);

// x rounded to `decimals` places, trailing zeros and a trailing point dropped ("-130", "12.5").
std::string rounded_text(double x, int decimals);

}  // namespace sg
