#include "keyframes/angle_units.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "keyframes/io/number_text.h"

namespace sg {

namespace {

// Exact degree preimages of a radian value lie within about two units in the last place of
// radians / kRadiansPerDegree (one for rounding the quotient, one because the spacing of doubles
// near the degree value can be up to twice the spacing near the radian value); eight leaves margin.
constexpr int kSearchUlps = 8;

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Visits center, then the doubles one, two, ... kSearchUlps steps above and below it.
template <class Visit>
void visit_neighbours(double center, Visit visit) {
  visit(center);
  double up = center;
  double down = center;
  for (int i = 0; i < kSearchUlps; ++i) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    visit(up);
    visit(down);
  }
}

// The degree value with the shortest text among those that convert to exactly `radians`,
// preferring the one nearest the plain quotient on a tie; NaN if there is none.
double shortest_exact_degrees(double radians) {
  double best = std::numeric_limits<double>::quiet_NaN();
  std::size_t best_length = std::numeric_limits<std::size_t>::max();
  visit_neighbours(radians_to_degrees(radians), [&](double degrees) {
    if (!same_bits(degrees_to_radians(degrees), radians)) return;
    const std::size_t length = shortest_text(degrees).size();
    if (length < best_length) {
      best = degrees;
      best_length = length;
    }
  });
  return best;
}

// The radian value nearest to `radians` that some degree value converts to exactly.
double nearest_reachable_radians(double radians) {
  double best = degrees_to_radians(radians_to_degrees(radians));
  double best_error = std::fabs(best - radians);
  visit_neighbours(radians_to_degrees(radians), [&](double degrees) {
    const double reached = degrees_to_radians(degrees);
    const double error = std::fabs(reached - radians);
    if (error < best_error) {
      best = reached;
      best_error = error;
    }
  });
  return best;
}

}  // namespace

double degrees_for_file(double radians) {
  if (!std::isfinite(radians)) return radians_to_degrees(radians);
  const double exact = shortest_exact_degrees(radians);
  if (!std::isnan(exact)) return exact;
  const double target = nearest_reachable_radians(radians);
  const double degrees = shortest_exact_degrees(target);
  return std::isnan(degrees) ? radians_to_degrees(target) : degrees;
}

}  // namespace sg
