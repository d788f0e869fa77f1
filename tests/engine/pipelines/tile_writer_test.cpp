// The pipelines' writer thread (engine/src/pipelines/tile_writer.h): tiles pushed from many
// threads at once land whole in the file, the queue's bound holds, a tile whose bands are all
// written leaves GDAL's block cache before commit(), and a write error reaches the workers and
// finish() instead of vanishing in the thread.

#include "pipelines/tile_writer.h"

#include <swath/error.h>
#include <swath/raster.h>

#include <gdal.h>
#include <gtest/gtest.h>

#include "scratch.h"

#include <filesystem>
#include <thread>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;

RasterSpec spec(BandType type) {
  RasterSpec s;
  s.width = 300;
  s.height = 200;
  s.bandDescriptions = {"a", "b"};
  s.type = type;
  s.creationOptions = {"BLOCKXSIZE=64", "BLOCKYSIZE=64"};
  return s;
}

/// The value the test writes at (band, row, column).
double valueAt(int band, int row, int column) { return band * 1e6 + row * 1000.0 + column + 0.25; }

TEST(TileWriter, TilesFromManyThreadsLandWhole) {
  const fs::path dir = test::freshTestDir("pipelines");
  for (const BandType type : {BandType::float64, BandType::float32}) {
    const fs::path out = dir / (type == BandType::float64 ? "f64.tif" : "f32.tif");
    const GIntBig cached = GDALGetCacheUsed64();
    {
      RasterWriter writer(out, spec(type));
      pipelines::TileWriter tiles(writer, 3);
      std::vector<std::thread> workers;
      for (int t = 0; t < 4; ++t) {
        workers.emplace_back([&, t] {
          // Worker t writes the 64-pixel tile columns t, t + 4, ...; the last ones are cut.
          for (int x0 = 64 * t; x0 < 300; x0 += 256) {
            for (int y0 = 0; y0 < 200; y0 += 64) {
              const RasterWindow w{x0, y0, std::min(64, 300 - x0), std::min(64, 200 - y0)};
              for (int band = 1; band <= 2; ++band) {
                pipelines::TileWriter::Band b = tiles.take();
                b.band = band;
                b.window = w;
                b.doubles.clear();
                b.floats.clear();
                for (int r = 0; r < w.height; ++r) {
                  for (int c = 0; c < w.width; ++c) {
                    const double v = valueAt(band, y0 + r, x0 + c);
                    if (type == BandType::float32) {
                      b.floats.push_back(static_cast<float>(v));
                    } else {
                      b.doubles.push_back(v);
                    }
                  }
                }
                tiles.push(std::move(b));
              }
            }
          }
        });
      }
      for (std::thread& w : workers) w.join();
      tiles.finish();
      EXPECT_EQ(GDALGetCacheUsed64(), cached);
      writer.commit();
    }
    const RasterReader r(out);
    for (int band = 1; band <= 2; ++band) {
      std::vector<double> v(300 * 200);
      r.read(band, RasterWindow{0, 0, 300, 200}, std::span<double>(v));
      for (int row = 0; row < 200; ++row) {
        for (int c = 0; c < 300; ++c) {
          const double expected = type == BandType::float32
                                      ? static_cast<float>(valueAt(band, row, c))
                                      : valueAt(band, row, c);
          ASSERT_EQ(v[static_cast<std::size_t>(row) * 300 + c], expected)
              << "band " << band << " row " << row << " column " << c;
        }
      }
    }
  }
}

TEST(TileWriter, AWriteErrorReachesTheWorkersAndFinish) {
  const fs::path dir = test::freshTestDir("pipelines");
  RasterWriter writer(dir / "out.tif", spec(BandType::float64));
  pipelines::TileWriter tiles(writer, 2);
  pipelines::TileWriter::Band bad;
  bad.band = 1;
  bad.window = RasterWindow{290, 0, 64, 64};  // past the raster's right edge
  bad.doubles.assign(64 * 64, 1.0);
  tiles.push(std::move(bad));
  // The thread fails on it; from then on every push rethrows, and so does finish().
  bool rethrown = false;
  for (int k = 0; k < 1000 && !rethrown; ++k) {
    pipelines::TileWriter::Band b;
    b.band = 1;
    b.window = RasterWindow{0, 0, 1, 1};
    b.doubles = {1.0};
    try {
      tiles.push(std::move(b));
    } catch (const Error& e) {
      rethrown = true;
      EXPECT_NE(e.getMessage().find("not inside the raster"), std::string::npos) << e.getMessage();
    }
    std::this_thread::yield();
  }
  EXPECT_TRUE(rethrown);
  EXPECT_THROW(tiles.finish(), Error);
}

}  // namespace
}  // namespace swath
