// The warm-started line-scanner groundToImage of the DEM-to-image pipeline
// (dem_to_image_line_scan.h).
#include "dem_to_image_line_scan.h"

#include <cmath>
#include <limits>
#include <type_traits>

namespace swath::dem_to_image {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The last two solutions of a row.
struct Chain {
  double line1 = kNaN, sample1 = kNaN;  // the last point solved
  double line2 = kNaN, sample2 = kNaN;  // the one before, next to it
  std::size_t piece = 0;

  line_scan::ProjectorGuess guess() const {
    line_scan::ProjectorGuess g;
    g.piece = piece;
    if (!std::isfinite(line1)) return g;
    const bool two = std::isfinite(line2);
    g.line = two ? 2.0 * line1 - line2 : line1;
    g.sample = two && std::isfinite(sample2) ? 2.0 * sample1 - sample2 : sample1;
    return g;
  }
  void push(const line_scan::ProjectorGuess& solved) {
    line2 = line1;
    sample2 = sample1;
    line1 = solved.line;
    sample1 = solved.sample;
    piece = solved.piece;
  }
  void gap() {
    line2 = kNaN;
    sample2 = kNaN;
  }
};

template <class M>
[[gnu::flatten]] void tileLoop(const line_scan::LineScanProjector& projector,
                               const typename M::Params& params, XyzIn ground,
                               std::span<const unsigned char> noHeight, int width, int height,
                               LineSampleOut pixels, std::span<PointStatus> status,
                               line_scan::ProjectorCounters& counters) {
  Chain rowStart;
  for (int r = 0; r < height; ++r) {
    const std::size_t begin = static_cast<std::size_t>(r) * static_cast<std::size_t>(width);
    Chain chain;
    chain.line1 = rowStart.line1;
    chain.sample1 = rowStart.sample1;
    chain.piece = rowStart.piece;
    bool first = true;
    for (std::size_t i = begin; i < begin + static_cast<std::size_t>(width); ++i) {
      if (noHeight[i]) {
        status[i] = PointStatus::invalidInput;
        chain.gap();
        continue;
      }
      line_scan::ProjectorGuess g = chain.guess();
      const ImageResult p =
          projector.solve<M>(params, ground.x[i], ground.y[i], ground.z[i], g, counters);
      pixels.line[i] = p.line;
      pixels.sample[i] = p.sample;
      status[i] = p.status;
      if (p.status != PointStatus::ok) {
        chain.gap();
        continue;
      }
      chain.push(g);
      if (first) {
        rowStart = Chain{};
        rowStart.push(g);
        first = false;
      }
    }
  }
}

}  // namespace

void lineScanTile(const line_scan::LineScanProjector& projector, XyzIn ground,
                  std::span<const unsigned char> noHeight, int width, int height,
                  LineSampleOut pixels, std::span<PointStatus> status, WarmCounters& counters) {
  line_scan::ProjectorCounters c;
  projector.withDistortion([&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    tileLoop<M>(projector, params, ground, noHeight, width, height, pixels, status, c);
  });
  counters.evaluations += c.evaluations;
  counters.coldStarts += c.fallbacks;
}

}  // namespace swath::dem_to_image
