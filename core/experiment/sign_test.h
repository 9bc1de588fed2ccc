// The paired sign test the robustness study reports per row (issue 13): for runs paired by
// seed, how often the graph beats open-loop, and the exact two-sided binomial p-value of that
// count under "either is as likely to win". Ties are dropped, as the test prescribes. With 5
// pairs the smallest possible p is 2/32 = 0.0625: five seeds can show a consistent direction,
// not significance at 5 %.
#pragma once

#include <vector>

namespace sg {

struct SignTest {
  int wins = 0;    // b > a
  int losses = 0;  // b < a
  int ties = 0;
  double p_two_sided = 1.0;
};

// a[i] and b[i] are one pair; the vectors must have the same size (std::invalid_argument).
SignTest paired_sign_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace sg
