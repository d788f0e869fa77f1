// ParallelTransform (engine/src/pipelines/parallel_transform.h): a batch of many slices on two
// threads, each with a clone of its own, gives the serial transformation's values and statuses
// bit for bit, in place and not, batch after batch on the same clones.

#include "pipelines/parallel_transform.h"

#include <swath/error.h>
#include <swath/srs.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace swath {
namespace {

TEST(ParallelTransform, ManySlicesOnTwoThreadsGiveTheSerialTransformsBits) {
  const Srs map = Srs::fromUserInput(
      "+proj=eqc +lat_ts=-4.6 +lon_0=137.4 +a=3396190 +b=3376200 +units=m +no_defs");
  const Srs geographic = geographicSrsOf(map);
  const SrsTransform serial(map, geographic);
  pipelines::ParallelTransform parallel{SrsTransform(map, geographic)};
  Executor executor({2});
  // Ten grains of the executor, and points it cannot transform (NaN, far outside).
  const std::size_t n = 10 * 16384 + 77;
  std::vector<double> x(n), y(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = -2.0e5 + 4.0e5 * std::sin(0.001 * static_cast<double>(k));
    y[k] = -1.5e5 + 3.0e5 * std::cos(0.0007 * static_cast<double>(k));
  }
  x[5] = NAN;
  y[n - 3] = INFINITY;
  for (int batch = 0; batch < 3; ++batch) {
    std::vector<double> ex = x, ey = y, ox(n), oy(n), ix = x, iy = y;
    std::vector<PointStatus> es(n), os(n), is(n);
    const BatchSummary expected = serial.transform(XyIn{x, y}, XyOut{ex, ey}, es);
    const BatchSummary out = parallel.transform(executor, XyIn{x, y}, XyOut{ox, oy}, os);
    const BatchSummary inPlace = parallel.transform(executor, XyIn{ix, iy}, XyOut{ix, iy}, is);
    EXPECT_EQ(os, es);
    EXPECT_EQ(is, es);
    EXPECT_EQ(out.counts, expected.counts);
    EXPECT_EQ(inPlace.firstFailureIndex, expected.firstFailureIndex);
    EXPECT_EQ(std::memcmp(ox.data(), ex.data(), n * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(oy.data(), ey.data(), n * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(ix.data(), ex.data(), n * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(iy.data(), ey.data(), n * sizeof(double)), 0);
    EXPECT_NE(es[5], PointStatus::ok);
  }
  std::vector<double> shortOut(n - 1);
  std::vector<PointStatus> st(n);
  EXPECT_THROW(parallel.transform(executor, XyIn{x, y}, XyOut{shortOut, y}, st), Error);
}

}  // namespace
}  // namespace swath
