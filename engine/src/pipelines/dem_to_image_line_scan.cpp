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

/// One point of a row: solved from its chain's guess, the chain moved on.
template <class M>
inline void solvePoint(const line_scan::LineScanProjector& projector,
                       const typename M::Params& params, XyzIn ground,
                       std::span<const unsigned char> noHeight, LineSampleOut pixels,
                       std::span<PointStatus> status, std::size_t i, Chain& chain,
                       Chain& rowStart, bool& firstOfRow,
                       line_scan::ProjectorCounters& counters) {
  if (noHeight[i]) {
    status[i] = PointStatus::invalidInput;
    chain.gap();
    return;
  }
  line_scan::ProjectorGuess g = chain.guess();
  const ImageResult p =
      projector.solve<M>(params, ground.x[i], ground.y[i], ground.z[i], g, counters);
  pixels.line[i] = p.line;
  pixels.sample[i] = p.sample;
  status[i] = p.status;
  if (p.status != PointStatus::ok) {
    chain.gap();
    return;
  }
  chain.push(g);
  if (firstOfRow) {
    rowStart = Chain{};
    rowStart.push(g);
    firstOfRow = false;
  }
}

/// The tile's rows in two halves, each its own chain of guesses (a row starts from the first
/// point of the row above it in the same half), advanced a point of each in turn: the two
/// chains do not depend on each other, so the processor overlaps their latencies (one
/// point's solve is a chain of dependent divisions and Horner steps).
template <class M>
[[gnu::flatten]] void tileLoop(const line_scan::LineScanProjector& projector,
                               const typename M::Params& params, XyzIn ground,
                               std::span<const unsigned char> noHeight, int width, int height,
                               LineSampleOut pixels, std::span<PointStatus> status,
                               line_scan::ProjectorCounters& counters) {
  const int half = (height + 1) / 2;
  const auto w = static_cast<std::size_t>(width);
  Chain startA, startB;
  for (int r = 0; r < half; ++r) {
    const int rb = half + r;
    const bool hasB = rb < height;
    Chain a, b;
    a.line1 = startA.line1;
    a.sample1 = startA.sample1;
    a.piece = startA.piece;
    b.line1 = startB.line1;
    b.sample1 = startB.sample1;
    b.piece = startB.piece;
    bool firstA = true, firstB = true;
    const std::size_t beginA = static_cast<std::size_t>(r) * w;
    const std::size_t beginB = static_cast<std::size_t>(rb) * w;
    for (std::size_t c = 0; c < w; ++c) {
      solvePoint<M>(projector, params, ground, noHeight, pixels, status, beginA + c, a, startA,
                    firstA, counters);
      if (hasB) {
        solvePoint<M>(projector, params, ground, noHeight, pixels, status, beginB + c, b,
                      startB, firstB, counters);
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
