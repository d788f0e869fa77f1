#include "simd/lanes.h"

#include <swath/line_projection.h>

namespace swath::line_scan {

void projectAlongLinesBatch(const LinePosesIn& poses, const double* x, const double* y,
                            const double* z, double viewSide, double focalScale,
                            const LineProjectionsOut& out, std::size_t n) {
  simd::projectAlongLines(poses, x, y, z, viewSide, focalScale, out, n);
}

}  // namespace swath::line_scan
