#include "simd/lanes.h"

#include <swath/dem_heights.h>

namespace swath {

std::size_t markMissingHeights(double* heights, unsigned char* missing, std::size_t n,
                               double nodata) {
  return simd::markMissingHeights(heights, missing, n, nodata);
}

void foldHeightRange(const double* heights, std::size_t n, double& low, double& high) {
  simd::foldHeightRange(heights, n, low, high);
}

}  // namespace swath
