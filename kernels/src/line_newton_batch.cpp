#include "simd/lanes.h"

#include <swath/line_newton.h>

namespace swath::line_scan {

void lineNewtonStepsBatch(const LineNewtonIn& in, const LineNewtonLimits& limits,
                          const LineNewtonOut& out, std::size_t n) {
  simd::lineNewtonSteps(in, limits, out, n);
}

}  // namespace swath::line_scan
