#pragma once
// The synthetic scene of the pipeline benchmarks (issue 7, section 3): swath synth's cameras
// (512 x 512 images, written once to a temporary folder with their ISDs) over the scene's DEM
// evaluated again at the benchmark's size (4096 x 4096 for the figure), so that the
// DEM is as large as asked while the cameras, the footprints and the relief stay the same.

#include <swath/synthetic/synthetic_scene.h>

#include <filesystem>
#include <map>
#include <string>

namespace swath::bench {

struct BenchScene {
  SyntheticScenePaths paths;  ///< ISDs and images (the scene's own DEM is not used)
  std::filesystem::path folder;

  /// The DEM GeoTIFF of size x size pixels over the scene, written on first use.
  const std::filesystem::path& dem(int size) {
    auto it = dems_.find(size);
    if (it != dems_.end()) return it->second;
    Executor executor;
    const SyntheticDem d = sceneDemAtSize(scene_, size, executor);
    const std::filesystem::path path = folder / ("dem_" + std::to_string(size) + ".tif");
    writeGridBand(path, d.grid, d.heightsM, "height");
    return dems_.emplace(size, path).first->second;
  }

  static BenchScene& instance() {
    static BenchScene scene;
    return scene;
  }

 private:
  BenchScene() {
    folder = std::filesystem::temp_directory_path() / "swath_bench_scene";
    SyntheticSceneOptions o;
    o.size = 512;
    Executor executor;
    scene_ = makeSyntheticScene(o, executor);
    writeSyntheticScene(folder / "scene", scene_);
    paths = syntheticScenePaths(folder / "scene");
  }

  SyntheticScene scene_;
  std::map<int, std::filesystem::path> dems_;
};

}  // namespace swath::bench
