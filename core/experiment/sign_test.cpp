#include "core/experiment/sign_test.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sg {

SignTest paired_sign_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("paired_sign_test: unpaired samples");
  SignTest t;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (b[i] > a[i])
      ++t.wins;
    else if (b[i] < a[i])
      ++t.losses;
    else
      ++t.ties;
  }
  const int n = t.wins + t.losses;
  if (n == 0) return t;
  // P(X <= k) for X ~ Binomial(n, 1/2), k the rarer outcome; doubled, at most 1.
  const int k = std::min(t.wins, t.losses);
  double tail = 0, term = std::pow(0.5, n);  // C(n, 0) / 2^n
  for (int i = 0; i <= k; ++i) {
    tail += term;
    term *= static_cast<double>(n - i) / static_cast<double>(i + 1);
  }
  t.p_two_sided = std::min(1.0, 2.0 * tail);
  return t;
}

}  // namespace sg
