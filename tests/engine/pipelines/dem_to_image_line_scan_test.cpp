// The line scanner's warm-started tile loop of dem2image and ortho
// (engine/src/pipelines/dem_to_image_line_scan.h): every point of a tile is the fast
// projector's solve() from its chain's guess (the first column down from the point above, each
// row from its first point), bit for bit, whether the rows run as lanes (a remove-closed
// distortion, eight rows or more) or point by point, under every SIMD target; the solutions
// are the model's groundToImage; holes in the DEM break a chain and nothing else; the warm
// starts hold the cost near one evaluation a point.

#include "pipelines/dem_to_image_line_scan.h"
#include "../sensors/line_scan_test_models.h"
#include "simd_targets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "bitwise.h"

namespace swath {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A tile of DEM-like ground points: the ground seen by a slanted grid of pixels, at heights
/// with relief from pixel to pixel, a few without a height, and a row beyond the image's end.
struct Tile {
  int width, height;
  std::vector<double> x, y, z;
  std::vector<unsigned char> noHeight;
};

Tile tileOver(const LineScanModel& m, int width, int height) {
  Tile t{width, height, {}, {}, {}, {}};
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  t.x.resize(n);
  t.y.resize(n);
  t.z.resize(n);
  t.noHeight.assign(n, 0);
  const double lines = m.state().lines, samples = m.state().samples;
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * width + c;
      // Rows down the image, columns across it; the last row beyond the image's end.
      const double line = r + 1 == height ? lines + 40.0 + 2.0 * c
                                          : 0.3 * lines + 1.7 * r + 0.2 * c;
      const double sample = 0.2 * samples + 1.9 * c + 0.3 * r;
      const double h = 150.0 * std::sin(0.37 * c + 0.23 * r) + 40.0 * std::cos(1.3 * c * r);
      const GroundResult g = m.imageToGround(line, sample, h);
      t.x[i] = g.xyzM[0];
      t.y[i] = g.xyzM[1];
      t.z[i] = g.xyzM[2];
    }
  }
  // Holes: single pixels, a run along a row, a run down the first column.
  for (const auto& [r, c] : {std::pair{1, 3}, {2, 10}, {2, 11}, {2, 12}, {4, 0}, {5, 0}}) {
    if (r < height && c < width) t.noHeight[static_cast<std::size_t>(r) * width + c] = 1;
  }
  return t;
}

/// What the tile loop promises, written out point by point: the chain's guess, then solve().
struct Chain {
  double line1 = kNaN, sample1 = kNaN, line2 = kNaN, sample2 = kNaN;
  std::size_t piece = 0;
};

void expectedTile(const line_scan::LineScanProjector& p, const Tile& t, std::vector<double>& line,
                  std::vector<double>& sample, std::vector<PointStatus>& status) {
  const auto solveAt = [&](std::size_t i, Chain& ch) {
    if (t.noHeight[i]) {
      status[i] = PointStatus::invalidInput;
      ch.line2 = ch.sample2 = kNaN;
      return;
    }
    line_scan::ProjectorGuess g;
    g.piece = ch.piece;
    if (std::isfinite(ch.line1)) {
      const bool two = std::isfinite(ch.line2);
      g.line = two ? 2.0 * ch.line1 - ch.line2 : ch.line1;
      g.sample = two && std::isfinite(ch.sample2) ? 2.0 * ch.sample1 - ch.sample2 : ch.sample1;
    }
    line_scan::ProjectorCounters counters;
    const ImageResult r = p.solve(t.x[i], t.y[i], t.z[i], g, counters);
    line[i] = r.line;
    sample[i] = r.sample;
    status[i] = r.status;
    if (r.status != PointStatus::ok) {
      ch.line2 = ch.sample2 = kNaN;
      return;
    }
    ch = {g.line, g.sample, ch.line1, ch.sample1, g.piece};
  };
  const auto w = static_cast<std::size_t>(t.width);
  std::vector<Chain> rows(static_cast<std::size_t>(t.height));
  Chain down;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    solveAt(r * w, down);
    rows[r] = {down.line1, down.sample1, kNaN, kNaN, down.piece};
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 1; c < w; ++c) solveAt(r * w + c, rows[r]);
  }
}

class LineScanTile : public ::testing::TestWithParam<std::string> {
 protected:
  LineScanModel model() const {
    return GetParam() == "ctx_transverse" ? test::ctxWithTransverse()
                                          : test::lineScanModelOf(GetParam());
  }
};

TEST_P(LineScanTile, EveryPointIsTheProjectorsSolveFromItsChainsGuess) {
  const LineScanModel m = model();
  const line_scan::LineScanProjector projector(m);
  for (const auto& [width, height] : {std::pair{37, 29}, {21, 5}, {1, 9}, {9, 1}, {6, 150}}) {
    const Tile t = tileOver(m, width, height);
    const std::size_t n = t.x.size();
    std::vector<double> wantLine(n, -1.0), wantSample(n, -1.0);
    std::vector<PointStatus> wantStatus(n, PointStatus::ok);
    expectedTile(projector, t, wantLine, wantSample, wantStatus);
    test::forEachSimdTarget([&](const std::string& target) {
      std::vector<double> line(n, -1.0), sample(n, -1.0);
      std::vector<PointStatus> status(n, PointStatus::ok);
      dem_to_image::WarmCounters counters;
      dem_to_image::lineScanTile(projector, XyzIn{t.x, t.y, t.z}, t.noHeight, width, height,
                                 LineSampleOut{line, sample}, status, counters);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(status[i], wantStatus[i]) << target << " " << width << "x" << height << " " << i;
        if (status[i] != PointStatus::ok) continue;
        ASSERT_TRUE(test::sameBits(line[i], wantLine[i])) << target << " " << i;
        ASSERT_TRUE(test::sameBits(sample[i], wantSample[i])) << target << " " << i;
      }
    });
  }
}

TEST_P(LineScanTile, SolutionsAreTheModelsAndTheWarmStartsHoldTheCost) {
  const LineScanModel m = model();
  const line_scan::LineScanProjector projector(m);
  const Tile t = tileOver(m, 64, 48);
  const std::size_t n = t.x.size();
  std::vector<double> line(n), sample(n);
  std::vector<PointStatus> status(n);
  dem_to_image::WarmCounters counters;
  dem_to_image::lineScanTile(projector, XyzIn{t.x, t.y, t.z}, t.noHeight, t.width, t.height,
                             LineSampleOut{line, sample}, status, counters);
  std::size_t solved = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (t.noHeight[i]) {
      EXPECT_EQ(status[i], PointStatus::invalidInput) << i;
      continue;
    }
    ASSERT_EQ(status[i], PointStatus::ok) << i;
    if (line[i] > m.state().lines) continue;  // the row beyond the image: an estimate
    const ImageResult exact = m.groundToImage(t.x[i], t.y[i], t.z[i]);
    ASSERT_EQ(exact.status, PointStatus::ok) << i;
    EXPECT_NEAR(line[i], exact.line, 1e-8) << i;
    EXPECT_NEAR(sample[i], exact.sample, 1e-8) << i;
    ++solved;
  }
  EXPECT_GT(solved, n * 9 / 10);
  // Warm: little more than one evaluation a point (the first of the tile starts cold).
  EXPECT_LT(static_cast<double>(counters.evaluations), 1.6 * static_cast<double>(n));
  EXPECT_EQ(counters.coldStarts, 0u);
}

INSTANTIATE_TEST_SUITE_P(Isds, LineScanTile,
                         ::testing::Values("ctx_isd.json", "ctxLineScan.json", "ctx_transverse"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& ch : name) {
                             if (ch == '.' || ch == '-') ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace swath
