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

}  // namespace swath::line_scan
