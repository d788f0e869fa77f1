// Memory does not grow across runs (issue 15, section 4): the raster pipelines, run again and
// again in one process, some to the end and some cancelled half-way (the path an interrupted
// run takes), keep the heap in use and the resident set where they stood after warm-up rounds.
// A leak of the order of one tile's buffers, a dataset, a writer thread or a record kept per
// output shows as steady growth. Its own executable and the ctest label `soak` (it takes tens
// of seconds).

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
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;

/// The process's anonymous resident memory (kB, RssAnon of /proc/self/status), once glibc has
/// handed back what it can (free lists are not leaks). Not the whole resident set: file-backed
/// pages (code, mapped libraries) fault in late and are dropped and re-read as the machine's
/// load moves them, which lifted the whole set's floor by 1.1 MB under load with no leak;
/// memory a leak holds is anonymous.
long residentKiB() {
  malloc_trim(0);
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("RssAnon:", 0) == 0) return std::stol(line.substr(8));
  }
  ADD_FAILURE() << "/proc/self/status has no RssAnon line";
  return 0;
}

/// What the program holds from malloc (kB), summed over every arena and mapped chunk: unlike
/// the resident set it does not move when an arena keeps or returns a few pages.
long heapInUseKiB() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<long>((info.uordblks + info.hblkhd) / 1024);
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
  // The baseline: the larger reading of the last two warm-up rounds. One reading can fall an
  // arena's few MB below the working size (seen under load: 12.5 MB, then 16 MB every round).
  long baseline = 0;
  for (int i = 0; i < kWarmUpRounds; ++i) {
    round();
    if (i >= kWarmUpRounds - 2) baseline = std::max(baseline, residentKiB());
  }
  std::vector<long> resident, heap;
  for (int i = 0; i < kMeasuredRounds; ++i) {
    round();
    resident.push_back(residentKiB());
    heap.push_back(heapInUseKiB());
  }
  const auto traceOf = [](const std::vector<long>& kib) {
    std::string trace;
    for (long value : kib) trace.append(" ").append(std::to_string(value));
    return trace;
  };
  std::printf("anonymous resident set after warm-up %ld kB; per round (kB):%s\n"
              "heap in use per round (kB):%s\n",
              baseline, traceOf(resident).c_str(), traceOf(heap).c_str());

  // The heap in use, first measured rounds against the last: the median of each window, so a
  // passing peak is not taken for growth, while a leak of more than about 25 kB a round is.
  // Seen without leaks: 2 to 4 kB a round, slowing down over 60 rounds (glibc's per-thread
  // caches and GDAL's and PROJ's bounded caches; valgrind finds no block more after 60 rounds
  // than after 20).
  constexpr std::size_t kWindow = 5;
  constexpr long kAllowedHeapGrowthKiB = 256;
  constexpr long kAllowedGrowthKiB = 1024;
  const auto medianOf = [](std::vector<long> window) {
    std::sort(window.begin(), window.end());
    return window[window.size() / 2];
  };
  const long heapFirst = medianOf({heap.begin(), heap.begin() + kWindow});
  const long heapLast = medianOf({heap.end() - kWindow, heap.end()});
  EXPECT_LE(heapLast - heapFirst, kAllowedHeapGrowthKiB)
      << "the heap in use grew from " << heapFirst << " kB to " << heapLast << " kB over "
      << kMeasuredRounds - static_cast<int>(kWindow) << " rounds:" << traceOf(heap);

  // The anonymous resident set also counts what malloc keeps and what is mapped outside it
  // (GDAL's and PROJ's own mappings, thread stacks). It moves in steps of an arena's few MB
  // from round to round (seen in the whole set: 58.8 and 62.9 MB alternating; in the anonymous
  // set 15.8 and 18.9 MB, the low reading once in the last window), so floors are compared: a
  // leak lifts every reading, the lowest too, while an arena kept for a round does not. The
  // last window's lowest reading against the first window's floor but one: a single reading
  // can also fall an arena below the working size (seen under load: 14.7 MB in a window of
  // 17.6 MB readings), which in the first window would pass for growth later.
  const auto floorOf = [](std::vector<long> window) {
    std::sort(window.begin(), window.end());
    return window[1];
  };
  const long residentFirst = floorOf({resident.begin(), resident.begin() + kWindow});
  const long residentLast = *std::min_element(resident.end() - kWindow, resident.end());
  EXPECT_LE(residentLast - residentFirst, kAllowedGrowthKiB)
      << "the anonymous resident set's floor rose from " << residentFirst << " kB to "
      << residentLast << " kB over " << kMeasuredRounds - static_cast<int>(kWindow)
      << " rounds:" << traceOf(resident);
  EXPECT_LE(residentLast - baseline, 2 * kAllowedGrowthKiB) << traceOf(resident);
}

}  // namespace
}  // namespace swath
