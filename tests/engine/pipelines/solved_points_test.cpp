// keepSolvedPoints and imageBoxOf (solved_points.h): which of a tile's points ortho resamples,
// the tally of the others' statuses with the first failure's index in the whole raster, and
// the box of image coordinates of the points inside the image.

#include "pipelines/solved_points.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace swath::pipelines {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SolvedPoints, PointsWithoutAHeightOrASolutionAreNodataAndTheFailuresTallied) {
  // A tile 3 wide at (10, 4) of a raster 20 wide: 2 rows.
  const std::vector<double> heights{1.0, kNaN, 2.0, 3.0, 4.0, kNaN};
  const std::vector<PointStatus> status{PointStatus::ok,           PointStatus::notConverged,
                                        PointStatus::ok,           PointStatus::outOfDomain,
                                        PointStatus::notConverged, PointStatus::ok};
  std::vector<double> line{0.5, 1.5, 2.5, 3.5, 4.5, 5.5};
  BatchSummary summary;
  EXPECT_EQ(keepSolvedPoints(heights, status, line, 10, 4, 3, 20, summary), 2u);
  EXPECT_EQ(line[0], 0.5);
  EXPECT_EQ(line[2], 2.5);
  for (std::size_t i : {1, 3, 4, 5}) EXPECT_TRUE(std::isnan(line[i])) << i;
  // Statuses of the points with a height only.
  EXPECT_EQ(summary.count(PointStatus::ok), 2u);
  EXPECT_EQ(summary.count(PointStatus::outOfDomain), 1u);
  EXPECT_EQ(summary.count(PointStatus::notConverged), 1u);
  EXPECT_EQ(summary.total(), 4u);
  // The tile's index 3 is its row 1, column 0: raster row 5, column 10.
  EXPECT_EQ(summary.firstFailureIndex, 5u * 20u + 10u);
  EXPECT_EQ(summary.firstFailureStatus, PointStatus::outOfDomain);

  // A first failure already known stays; counts add up.
  std::vector<double> again{0.5, 1.5, 2.5, 3.5, 4.5, 5.5};
  BatchSummary earlier;
  earlier.firstFailureIndex = 7;
  earlier.firstFailureStatus = PointStatus::notConverged;
  keepSolvedPoints(heights, status, again, 10, 4, 3, 20, earlier);
  EXPECT_EQ(earlier.firstFailureIndex, 7u);
  EXPECT_EQ(earlier.total(), 4u);

  // All solved: nothing tallied but ok.
  const std::vector<PointStatus> allOk(6, PointStatus::ok);
  std::vector<double> fine{0.5, 1.5, 2.5, 3.5, 4.5, 5.5};
  BatchSummary clean;
  EXPECT_EQ(keepSolvedPoints(heights, allOk, fine, 10, 4, 3, 20, clean), 2u);
  EXPECT_TRUE(clean.allOk());
  EXPECT_EQ(clean.count(PointStatus::ok), 4u);
}

TEST(SolvedPoints, TheImageBoxHoldsThePointsInsideTheImageOnly) {
  // 11 points (not a multiple of the four running bounds), the extremes in different lanes
  // and in the tail; points outside the image or NaN do not count.
  const std::vector<double> line{5.0, kNaN, 3.0, 7.0, -1.0, 6.0, 101.0, 2.0, 4.0, 8.5, 100.0};
  const std::vector<double> sample{5.0, 9.0, 51.0, 4.0, 2.0, -0.5, 6.0, 49.0, 50.0, 1.25, 3.0};
  const ImageBox b = imageBoxOf(line, sample, 100.0, 51.0);
  EXPECT_EQ(b.lineMin, 2.0);
  EXPECT_EQ(b.lineMax, 100.0);
  EXPECT_EQ(b.sampleMin, 1.25);
  EXPECT_EQ(b.sampleMax, 51.0);
  const ImageBox none = imageBoxOf(std::vector<double>{kNaN, -3.0}, std::vector<double>{1.0, 1.0},
                                   100.0, 51.0);
  EXPECT_EQ(none.lineMin, std::numeric_limits<double>::infinity());
  EXPECT_EQ(none.lineMax, -std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace swath::pipelines
