// The boundary test of tiles no image pixel sees (engine/src/pipelines/outside_tile.h): the
// boundary's order, and each condition of the decision on curves made by hand.
#include "pipelines/outside_tile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <numbers>
#include <set>
#include <utility>
#include <limits>
#include <vector>

namespace swath::pipelines {
namespace {

constexpr double kLines = 1000.0, kSamples = 800.0;

/// A closed curve of image points: a circle of `radius` around (line, sample), n points.
struct Curve {
  std::vector<double> line, sample;
  std::vector<PointStatus> status;

  Curve(double centreLine, double centreSample, double radius, int n) {
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      line.push_back(centreLine + radius * std::cos(a));
      sample.push_back(centreSample + radius * std::sin(a));
    }
    status.assign(line.size(), PointStatus::ok);
  }
  Curve shifted(double dLine, double dSample) const {
    Curve c = *this;
    for (double& l : c.line) l += dLine;
    for (double& s : c.sample) s += dSample;
    return c;
  }
  LineSampleIn points() const { return {line, sample}; }
};

BoundaryVerdict verdict(const Curve& low, const Curve& high) {
  return classifyBoundary(low.points(), low.status, high.points(), high.status, kLines,
                          kSamples);
}

bool misses(const Curve& low, const Curve& high) {
  return verdict(low, high) == BoundaryVerdict::outside;
}

TEST(TileBoundary, GoesRoundOnceWithEveryCorner) {
  std::vector<int> rows, columns;
  tileBoundary(100, 50, 20, 10, 8, rows, columns);
  std::vector<std::pair<int, int>> points;
  for (std::size_t i = 0; i < rows.size(); ++i) points.emplace_back(rows[i], columns[i]);
  // Top 100, 108, 116; right 50, 58; bottom 119, 111, 103; left 59, 51.
  const std::vector<std::pair<int, int>> expected = {
      {50, 100}, {50, 108}, {50, 116}, {50, 119}, {58, 119}, {59, 119}, {59, 111},
      {59, 103}, {59, 100}, {51, 100}};
  EXPECT_EQ(points, expected);
  EXPECT_EQ(std::set(points.begin(), points.end()).size(), points.size());
}

TEST(TileBoundary, LineAndSinglePixelTiles) {
  std::vector<int> rows, columns;
  tileBoundary(3, 7, 1, 20, 8, rows, columns);
  EXPECT_EQ(rows, (std::vector<int>{7, 15, 23, 26}));
  EXPECT_EQ(columns, (std::vector<int>{3, 3, 3, 3}));
  tileBoundary(3, 7, 1, 1, 8, rows, columns);
  EXPECT_EQ(rows, std::vector<int>{7});
  EXPECT_EQ(columns, std::vector<int>{3});
}

TEST(ClassifyBoundary, FarCurveIsOutside) {
  const Curve low(2500.0, 400.0, 300.0, 64);
  EXPECT_TRUE(misses(low, low.shifted(5.0, 0.0)));
  EXPECT_TRUE(misses(low.shifted(-4000.0, 0.0), low.shifted(-3995.0, 0.0)));
}

TEST(ClassifyBoundary, CurveCrossingTheImageIsUndecided) {
  const Curve low(1100.0, 400.0, 300.0, 64);  // overlaps the last 200 lines
  EXPECT_EQ(verdict(low, low), BoundaryVerdict::undecided);
}

TEST(ClassifyBoundary, CurveSeenWholeIsInside) {
  const Curve low(500.0, 400.0, 300.0, 64);
  EXPECT_EQ(verdict(low, low.shifted(2.0, -1.0)), BoundaryVerdict::inside);
  // One point of the high curve beyond the last line: not wholly seen.
  Curve high = low;
  high.line[0] = 1000.5;
  EXPECT_EQ(verdict(low, high), BoundaryVerdict::undecided);
}

TEST(ClassifyBoundary, ImageInsideTheCurveIsUndecided) {
  // The whole image within the tile's footprint: no boundary point comes near it.
  const Curve low(500.0, 400.0, 5000.0, 256);
  EXPECT_EQ(verdict(low, low.shifted(3.0, 3.0)), BoundaryVerdict::undecided);
}

TEST(ClassifyBoundary, MarginAroundTheImage) {
  // 64 points on a circle of radius 300: chords of 29.4 px, a margin of 2 + 7.4 px.
  const double radius = 300.0;
  const Curve near(1000.0 + radius + 8.0, 400.0, radius, 64);
  EXPECT_FALSE(misses(near, near));
  const Curve clear(1000.0 + radius + 11.0, 400.0, radius, 64);
  EXPECT_TRUE(misses(clear, clear));
}

TEST(ClassifyBoundary, ParallaxAcrossTheImageIsUndecided) {
  // Each curve clear of the image, but their points move across it between the two heights.
  const Curve far(-600.0, 400.0, 100.0, 64);
  EXPECT_EQ(verdict(far, far.shifted(2200.0, 0.0)), BoundaryVerdict::undecided);
  // Beside the image: a parallax of more than a quarter of its smaller side (200 px) is
  // refused, a smaller one accepted.
  const Curve beside(300.0, -150.0, 20.0, 64);
  EXPECT_EQ(verdict(beside, beside.shifted(300.0, 0.0)), BoundaryVerdict::undecided);
  EXPECT_TRUE(misses(beside, beside.shifted(150.0, 0.0)));
}

TEST(ClassifyBoundary, EstimatesFarBeyondTheImageAreClamped) {
  // Scattered lines far beyond the last one (a line scanner's estimates beyond its pose
  // table): the chords between them would make the margin cover the image.
  Curve scattered(1300.0, 400.0, 20.0, 64);
  for (std::size_t i = 0; i < scattered.line.size(); i += 2) scattered.line[i] += 1500.0;
  EXPECT_TRUE(misses(scattered, scattered));
}

TEST(ClassifyBoundary, AnyPointWithoutSolutionIsNot) {
  const Curve low(2500.0, 400.0, 300.0, 64);
  Curve failed = low;
  failed.status[17] = PointStatus::notConverged;
  EXPECT_FALSE(misses(low, failed));
  Curve nan = low;
  nan.sample[3] = std::nan("");
  EXPECT_FALSE(misses(nan, low));
  const Curve empty(0.0, 0.0, 0.0, 0);
  EXPECT_FALSE(misses(empty, empty));
}

/// A camera that sees the grid itself: line = row + 0.01 h, sample = column (toBody puts the
/// column, row and height in x, y, z).
struct GridCamera final : dem_to_image::ExactSolver {
  void solve(XyzIn ground, std::span<const unsigned char> noHeight, int width, int height,
             LineSampleOut pixels, std::span<PointStatus> status) const override {
    for (std::size_t i = 0; i < static_cast<std::size_t>(width) * height; ++i) {
      if (noHeight[i]) {
        status[i] = PointStatus::invalidInput;
        continue;
      }
      pixels.line[i] = ground.y[i] + 0.01 * ground.z[i];
      pixels.sample[i] = ground.x[i];
      status[i] = PointStatus::ok;
    }
  }
};

TEST(MarkPixelsOutsideImage, SplitsOnlyWhereTheFootprintsEdgeCrosses) {
  const auto toBody = [](std::span<const int> rows, std::span<const int> columns,
                         std::span<const double> heights, XyzOut out) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      out.x[i] = columns[i];
      out.y[i] = rows[i];
      out.z[i] = heights[i];
    }
  };
  constexpr int kSize = 256;
  std::vector<double> heights(kSize * kSize, 100.0);  // line = row + 1
  std::vector<unsigned char> noHeight(heights.size(), 0);
  noHeight[200 * kSize + 7] = 1;  // no height (NaN, as the callers give it): left as it is
  heights[200 * kSize + 7] = std::numeric_limits<double>::quiet_NaN();
  OutsideTileScratch scratch;
  // An image of 100 lines and 1000 samples sees rows 0 to 99 of the tile.
  const std::size_t marked =
      markPixelsOutsideImage(toBody, GridCamera{}, 0, 0, kSize, kSize, heights, noHeight, 100.0,
                             1000.0, kSmallestBlock, scratch);
  // The tile, then its halves of 128 rows, then blocks of 64 and 32 rows along line 100:
  // rows 128 and below are outside, the block of rows 96 to 127 is as small as blocks go.
  EXPECT_EQ(marked, 128u * kSize - 1);
  for (int r = 0; r < kSize; ++r) {
    for (int c = 0; c < kSize; ++c) {
      const unsigned char m = noHeight[static_cast<std::size_t>(r) * kSize + c];
      if (r == 200 && c == 7) {
        EXPECT_EQ(m, 1);
      } else {
        EXPECT_EQ(m, r >= 128 ? kOutsideImage : 0) << r << ", " << c;
      }
    }
  }
  // The tile whole or nothing: nothing, since the image sees part of it.
  std::fill(noHeight.begin(), noHeight.end(), 0);
  EXPECT_EQ(markPixelsOutsideImage(toBody, GridCamera{}, 0, 0, kSize, kSize, heights, noHeight,
                                   100.0, 1000.0, kSize, scratch),
            0u);
  // Moved 300 rows down, the image sees none of it.
  EXPECT_EQ(markPixelsOutsideImage(toBody, GridCamera{}, 0, 300, kSize, kSize, heights,
                                   noHeight, 100.0, 1000.0, kSize, scratch),
            heights.size());
}

}  // namespace
}  // namespace swath::pipelines
