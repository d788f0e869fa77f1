#include "simd/lanes.h"

#include <swath/resample.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace swath {

void resampleBatch(ResampleMethod method, const ImageWindow& window, LineSampleIn pixels,
                   std::span<float> out, float nodata) {
  checkBatchSizes("resampleBatch", out.size(), pixels);
  const auto [line, sample] = pixels.arrays();
  // Bilinear by SIMD lanes (simd/resample_lanes.cpp, resampleAt's bits), whose gathers take
  // 32-bit pixel offsets within the window.
  const auto offsets = static_cast<std::int64_t>(window.stride) * window.rows;
  if (method == ResampleMethod::bilinear && window.stride >= 0 &&
      offsets <= std::numeric_limits<std::int32_t>::max()) {
    simd::resampleBilinear(window, line, sample, out.data(), nodata, out.size());
    return;
  }
  const auto run = [&]<ResampleMethod m>() {
    for (std::size_t i = 0; i < out.size(); ++i) {
      const double v = resampleAt<m>(window, line[i], sample[i]);
      out[i] = std::isnan(v) ? nodata : static_cast<float>(v);
    }
  };
  switch (method) {
    case ResampleMethod::nearest: run.template operator()<ResampleMethod::nearest>(); break;
    case ResampleMethod::bilinear: run.template operator()<ResampleMethod::bilinear>(); break;
    case ResampleMethod::cubic: run.template operator()<ResampleMethod::cubic>(); break;
  }
}

}  // namespace swath
