// Turning a densely sampled trajectory into few linear keys: Ramer-Douglas-Peucker over whole
// pose vectors, for importing q(t) tables (CSV) recorded or exported by other tools.
#pragma once

#include <cstddef>
#include <vector>

namespace sg {

struct Decimation {
  std::vector<std::size_t> kept;  // indices of the samples kept, increasing; first and last
  double max_error = 0;           // largest deviation of a sample from the kept polyline
};

// Keeps the first and the last sample and, recursively, the sample that deviates most from the
// straight line between two kept ones while that deviation exceeds `tolerance`. A sample's
// deviation is the largest over its values of |value - the line's value at its time| (time
// stays exact: the error is what q(t) would be off at that instant). So every sample lies
// within tolerance of the linear interpolation of the kept ones, and samples on a straight
// line are dropped. times strictly increase; each row has the same number of values.
Decimation decimate_samples(const std::vector<double>& times,
                            const std::vector<std::vector<double>>& rows, double tolerance);

}  // namespace sg
