#include <swath/distortion_models.h>
#include <swath/error.h>
#include <swath/workloads/distortion_bench_sets.h>

#include <random>

namespace swath {
namespace {

// Coefficients as in throughput.md's "detail" column, from the ISDs it names.
std::vector<DistortionBenchSet> makeSets() {
  return {
      {RADIAL, "RADIAL", "ctx_isd.json",
       {-0.0073433925920054505, 2.8375878636241697e-05, 1.2841989124027099e-08}, 352.9271664,
       30.0, 3.8, 59.7},
      {TRANSVERSE, "TRANSVERSE", "messmdis_isd.json",
       {0.0, 1.001854269623802, 0.0, 0.0, -0.0005094440474941111, 0.0, 1.004010471468856e-05,
        0.0, 1.004010471468856e-05, 0.0, 0.0, 0.0, 1.0, 0.0009060010594996751, 0.0,
        0.0003574842626620758, 0.0, 1.004010471468856e-05, 0.0, 1.004010471468856e-05},
       549.5535053027719, 7.0, 107.6, 12.7},
      {KAGUYALISM, "KAGUYALISM", "kaguyatc_isd.json",
       {-0.0725, -0.0009649900000000001, 0.00098441, 8.5773e-06, -3.7438e-06, 0.0214, -0.0013796,
        1.3502e-05, 2.7251e-06, -6.193800000000001e-06},
       72.45, 22.0, 19.0, 49.3},
      {DAWNFC, "DAWNFC", "dawnfc_isd.json", {9.2e-06}, 150.08, 7.0, 21.3, 3.9},
      {LROLROCNAC, "LROLROCNAC", "lrolroc_isd.json", {1.81e-05}, 699.62, 17.7, 3.9, 28.6},
      {CAHVOR, "CAHVOR", "synthetic CAHVOR", {1e-4, -2.5e-4, 3e-7, 0.35, -0.2, 0.0}, 34.0, 12.0,
       5.7, 43.6},
      // With INS-533001_OD_K[0..1] (QUIRKS D1).
      {LUNARORBITER, "LUNARORBITER", "lohighcamera_isd.json",
       {-3e-06, 8e-07, -1.11, 0.3, 0.00027963, -2.869e-08}, 609.28, 50.0, 3.6, 3.6},
      {RADTAN, "RADTAN", "dawnfc_radtan.json", {8.4e-06, 0.0, 0.0, 0.0, 0.0}, 150.07, 7.0, 29.8,
       7.0},
      {KPLOSHADOWCAM, "KPLOSHADOWCAM", "KPLO ShadowCam IK", {-1.741e-05}, 699.275, 18.9, 3.6,
       36.9},
  };
}

}  // namespace

std::span<const DistortionBenchSet> distortionBenchSets() {
  static const std::vector<DistortionBenchSet> sets = [] {
    std::vector<DistortionBenchSet> s = makeSets();
    // One set per model, in the model list's order: the table is indexed by DistortionType.
    if (s.size() != DistortionModels::kSize) throw Error(Error::ALGORITHM, "bench sets", "");
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (static_cast<std::size_t>(s[i].type) != i) {
        throw Error(Error::ALGORITHM, "bench sets out of DistortionType order", "");
      }
    }
    return s;
  }();
  return sets;
}

const DistortionBenchSet& distortionBenchSet(DistortionType type) {
  return distortionBenchSets()[static_cast<std::size_t>(type)];
}

void distortionBenchPoints(const DistortionBenchSet& set, std::size_t count,
                           std::vector<double>& x, std::vector<double>& y) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> u(-set.halfRangeMm, set.halfRangeMm);
  x.resize(count);
  y.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    x[i] = u(rng);
    y[i] = u(rng);
  }
}

}  // namespace swath
