#pragma once
// One distortion direction's batch face against its one-point face, bit for bit and status
// for status, under every SIMD target, for the option sets whose lanes stop at different
// steps: the defaults, tight tolerances, and caps of one and two Newton steps.

#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "simd_targets.h"

namespace swath::test {

inline void expectBatchGivesTheOnePointBits(const DistortionModel& model, bool remove,
                                            const std::vector<double>& x,
                                            const std::vector<double>& y) {
  distortion::SolveOptions tight;
  tight.precision = 1e-12;
  tight.tolerance = 1e-12;
  distortion::SolveOptions one;
  one.maxIterations = 1;
  distortion::SolveOptions two;
  two.maxIterations = 2;
  const std::size_t n = x.size();
  forEachSimdTarget([&](const std::string& target) {
    for (const distortion::SolveOptions& options : {distortion::SolveOptions{}, tight, one, two}) {
      std::vector<double> ox(n), oy(n);
      std::vector<PointStatus> st(n);
      if (remove) {
        removeDistortionBatch(model, XyIn{x, y}, XyOut{ox, oy}, st, options);
      } else {
        applyDistortionBatch(model, XyIn{x, y}, XyOut{ox, oy}, st, options);
      }
      for (std::size_t i = 0; i < n; ++i) {
        const DistortionPoint p = remove ? removeDistortionPoint(model, x[i], y[i], options)
                                         : applyDistortionPoint(model, x[i], y[i], options);
        ASSERT_EQ(st[i], p.status) << target << ", point " << i;
        ASSERT_EQ(std::memcmp(&ox[i], &p.x, sizeof p.x), 0) << target << ", point " << i;
        ASSERT_EQ(std::memcmp(&oy[i], &p.y, sizeof p.y), 0) << target << ", point " << i;
      }
    }
  });
}

}  // namespace swath::test
