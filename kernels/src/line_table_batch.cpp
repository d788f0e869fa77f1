#include "simd/lanes.h"

#include <swath/line_table_batch.h>

namespace swath::line_scan {

void tableRootsBatch(const LineTable& t, XyzIn ground, double stopStep,
                     std::span<double> lines) {
  const std::size_t n = lines.size();
  checkBatchSizes("tableRootsBatch", n, ground);
  simd::tableRoots(t, ground.x.data(), ground.y.data(), ground.z.data(), stopStep, lines.data(),
                   n);
}

void exactSearchStartsBatch(const LineTable& t, const double* lines, double* starts,
                            std::size_t n) {
  simd::exactSearchStarts(t, lines, starts, n);
}

void sampleStartsBatch(const LineTable& t, const double* px, const double* py,
                       const double* samples, double* starts, std::size_t n) {
  simd::sampleStarts(t, px, py, samples, starts, n);
}

}  // namespace swath::line_scan
