#pragma once
/// A DEM tile's heights as the pipelines take them: the missing ones marked (and set to NaN),
/// and the range of the others, by SIMD lanes (a tile has tens of thousands of pixels, and these
/// loops ran at 11 to 22 instructions a pixel as scalar code).

#include <cstddef>

namespace swath {

/// heights[k] missing where it is NaN or equals `nodata` (a NaN nodata: NaN only); a missing
/// height becomes a quiet NaN and missing[k] 1, the others keep their value and missing[k] 0.
/// Returns how many are missing.
std::size_t markMissingHeights(double* heights, unsigned char* missing, std::size_t n,
                               double nodata);

/// The least and greatest of heights[k], k < n, that are not NaN, folded into `low` and `high`
/// (left as they are where every height is NaN).
void foldHeightRange(const double* heights, std::size_t n, double& low, double& high);

}  // namespace swath
