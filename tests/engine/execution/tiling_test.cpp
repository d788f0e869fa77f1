#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/execution/tiling.h>

#include <atomic>
#include <vector>

namespace swath {
namespace {

TEST(TileGrid, CutsTheLastRowAndColumnShort) {
  const TileGrid grid(1000, 300, 256, 128);
  EXPECT_EQ(grid.tilesAcross(), 4);
  EXPECT_EQ(grid.tilesDown(), 3);
  const Tile last = grid.tile(grid.tileCount() - 1);
  EXPECT_EQ(last.x0, 768);
  EXPECT_EQ(last.y0, 256);
  EXPECT_EQ(last.width, 232);
  EXPECT_EQ(last.height, 44);
}

TEST(TileGrid, RejectsEmptySizes) {
  EXPECT_THROW(TileGrid(0, 10, 4, 4), Error);
  EXPECT_THROW(TileGrid(10, 10, 4, -1), Error);
}

struct Scratch {
  static inline std::atomic<int> constructed{0};
  std::vector<double> buffer;
  Scratch() { constructed.fetch_add(1); }
};

TEST(ForEachTile, VisitsEveryPixelOnceAndReusesScratchPerThread) {
  const int w = 1037, h = 611;
  const TileGrid grid(w, h, 128, 64);
  std::vector<std::atomic<int>> hits(static_cast<std::size_t>(w) * h);
  Executor executor({2, 1, Partitioner::automatic});
  Scratch::constructed = 0;
  const BatchSummary s = forEachTile<Scratch>(executor, grid, [&](const Tile& t, Scratch& sc) {
    sc.buffer.resize(t.pixelCount());  // grows once per thread, then reused
    std::vector<PointStatus> st(t.pixelCount(), PointStatus::ok);
    for (int y = t.y0; y < t.y0 + t.height; ++y) {
      for (int x = t.x0; x < t.x0 + t.width; ++x) {
        hits[static_cast<std::size_t>(y) * w + x].fetch_add(1);
      }
    }
    return BatchSummary::of(st);
  });
  for (const auto& hit : hits) ASSERT_EQ(hit.load(), 1);
  EXPECT_EQ(s.total(), hits.size());
  EXPECT_LE(Scratch::constructed.load(), executor.threads());
}

}  // namespace
}  // namespace swath
