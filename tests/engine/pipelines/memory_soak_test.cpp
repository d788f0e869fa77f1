// Memory does not grow across runs (issue 15, section 4): the raster pipelines, run again and
// again in one process, some to the end and some cancelled half-way (the path an interrupted
// run takes), keep the process's resident set where it stood after warm-up rounds. A leak of
// the order of one tile's buffers, a dataset or a writer thread per run shows as steady
// growth. Its own executable and the ctest label `soak` (it takes tens of seconds).

#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/pipelines/geolocation_grid.h>
#include <swath/pipelines/orthoimage.h>
#include <swath/progress.h>
#include <swath/sensors/sensor_model.h>
#include <swath/surface/dem_surface.h>
#include <swath/synthetic/synthetic_scene.h>

#include <gtest/gtest.h>

#include "scratch.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <malloc.h>
#include <string>
#include <unistd.h>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;

/// The process's resident set (kB), from /proc/self/statm, once glibc has handed back what it
/// can (free lists are not leaks).
long residentKiB() {
  malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/// A GDAL-style progress callback that asks to stop half-way.
int cancelAtHalf(double fraction, const char*, void*) { return fraction < 0.5 ? 1 : 0; }

TEST(MemorySoak, RepeatedPipelineRunsKeepTheResidentSet) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer's allocator keeps freed memory in quarantine: the resident set "
                  "says nothing about swath's (LeakSanitizer checks leaks there)";
#endif
  const fs::path dir = test::freshTestDir("memory_soak");
  SyntheticSceneOptions sceneOptions;
  sceneOptions.size = 160;
  sceneOptions.seed = 9;
  Executor executor({2});
  writeSyntheticScene(dir / "scene", makeSyntheticScene(sceneOptions, executor));
  const SyntheticScenePaths paths = syntheticScenePaths(dir / "scene");
  const SensorModel lineScan = SensorModel::fromIsdFile(paths.lineScanIsd);
  const SensorModel frame = SensorModel::fromIsdFile(paths.frameIsd);
  const Progress cancelling = Progress::fromGdal(cancelAtHalf, nullptr);

  // One round: every pipeline to the end, and dem2image and ortho cancelled half-way.
  const auto round = [&] {
    demToImage(lineScan, paths.dem, dir / "lut.tif", DemToImageOptions{}, executor);
    EXPECT_THROW(demToImage(frame, paths.dem, dir / "lut_cancelled.tif", DemToImageOptions{},
                            executor, cancelling),
                 Error);
    const DemSurface dem = DemSurface::fromFile(paths.dem);
    OrthoOptions ortho;
    ortho.method = ResampleMethod::cubic;
    writeOrthoimage(frame, paths.frameImage, dem, dir / "ortho.tif", ortho, executor);
    EXPECT_THROW(writeOrthoimage(lineScan, paths.lineScanImage, dem, dir / "ortho_cancelled.tif",
                                 ortho, executor, cancelling),
                 Error);
    GeolocationGridOptions grid;
    grid.step = 2;
    grid.dem = paths.dem;
    grid.image = paths.lineScanImage;
    writeGeolocationGrid(lineScan, dir / "geoloc.tif", grid, executor);
    EXPECT_FALSE(fs::exists(dir / "lut_cancelled.tif"));
    EXPECT_FALSE(fs::exists(dir / "ortho_cancelled.tif"));
  };

  // Warm-up: GDAL's drivers, block cache and PROJ's database, oneTBB's workers, allocator
  // arenas reach their working size in the first rounds.
  constexpr int kWarmUpRounds = 4;
  constexpr int kMeasuredRounds = 16;
  for (int i = 0; i < kWarmUpRounds; ++i) round();
  const long baseline = residentKiB();
  std::vector<long> resident;
  for (int i = 0; i < kMeasuredRounds; ++i) {
    round();
    resident.push_back(residentKiB());
  }
  // The median of the last rounds against that of the first measured ones: one-off steps (a
  // cache filling once) and passing peaks are not taken for growth, a per-run leak of more
  // than about 100 kB is.
  constexpr std::size_t kWindow = 5;
  const auto medianOf = [](std::vector<long> window) {
    std::sort(window.begin(), window.end());
    return window[window.size() / 2];
  };
  const long first = medianOf({resident.begin(), resident.begin() + kWindow});
  const long last = medianOf({resident.end() - kWindow, resident.end()});
  std::string trace;
  for (long kib : resident) trace.append(" ").append(std::to_string(kib));
  std::printf("resident set after warm-up %ld kB; per round (kB):%s\n", baseline, trace.c_str());
  constexpr long kAllowedGrowthKiB = 1024;
  EXPECT_LE(last - first, kAllowedGrowthKiB)
      << "the resident set grew from " << first << " kB to " << last << " kB over "
      << kMeasuredRounds - static_cast<int>(kWindow) << " rounds:" << trace;
  EXPECT_LE(resident.back() - baseline, 2 * kAllowedGrowthKiB) << trace;
}

}  // namespace
}  // namespace swath
