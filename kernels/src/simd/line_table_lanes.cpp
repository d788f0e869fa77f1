// The line-scan table's root (line_table.h) as SIMD lanes across ground points: the very
// templates the one-point tableRoot runs with T = double (lineFirstGuessOf, clampToTable,
// tableRootStepOf), instantiated on a Highway vector (lane_vector-inl.h), the nodes and the
// bend by gathers. Each lane steps until tableRoot would stop and keeps its line from then
// on (masks), so every target gives the one-point bits. The exact search's starts
// (exactSearchStartOf, coldSampleOf) likewise, their tables by gathers. No FMA (as every
// lane file).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/line_table_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_vector-inl.h"
#include "simd/lanes.h"

#include <swath/line_table.h>
#include <swath/simd_target.h>

#include <algorithm>
#include <limits>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// Vectors per lane value: two, so that one vector's gathers and division overlap the
/// other's.
constexpr int kTableVectors = 2;

HWY_FLATTEN void TableRoots(const line_scan::LineTable& t, const double* HWY_RESTRICT x,
                            const double* HWY_RESTRICT y, const double* HWY_RESTRICT z,
                            double stopStep, double* HWY_RESTRICT lines, std::size_t n) {
  constexpr int N = kTableVectors;
  using Lane = LaneVectorOf<N>;
  const std::size_t lanes = laneCount<N>();
  const double* const in[3] = {x, y, z};
  const Lane noRoot = Lane::Constant(std::numeric_limits<double>::quiet_NaN());
  const Lane firstLine = Lane::Constant(line_scan::tableFirstLine(t));
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    Lane p[3];
    for (int c = 0; c < 3; ++c) p[c] = loadLanesCount<N>(in[c] + i, count);
    // tableRootStart: a lane without a finite first guess has no root; it steps from the
    // table's first line, unused, so that its gathers stay inside the table.
    const Lane guess = line_scan::lineFirstGuessOf(t, p);
    const auto started = guess - guess == 0.0;
    Lane line = select(started, line_scan::clampToTable(t, guess), firstLine);
    auto running = started;
    auto rooted = started;
    for (int step = 0; step < line_scan::kMaxTableSteps && anyOf(running); ++step) {
      const line_scan::TableStepOf<Lane> s = line_scan::tableRootStepOf(t, p, stopStep, line);
      line = select(running && !s.failed, s.next, line);
      rooted = rooted && !(running && s.failed);
      running = running && !s.found && !s.failed;
    }
    // A lane still running after the last step keeps its line, as tableRoot.
    line = select(rooted, line, noRoot);
    storeLanesCount(line, lines + i, count);
  }
}

HWY_FLATTEN void ExactSearchStarts(const line_scan::LineTable& t,
                                   const double* HWY_RESTRICT lines,
                                   double* HWY_RESTRICT starts, std::size_t n) {
  constexpr int N = 2;
  const std::size_t lanes = laneCount<N>();
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    storeLanesCount(line_scan::exactSearchStartOf(t, loadLanesCount<N>(lines + i, count)),
                    starts + i, count);
  }
}

HWY_FLATTEN void SampleStarts(const line_scan::LineTable& t, const double* HWY_RESTRICT px,
                              const double* HWY_RESTRICT py,
                              const double* HWY_RESTRICT samples,
                              double* HWY_RESTRICT starts, std::size_t n) {
  constexpr int N = 2;
  const std::size_t lanes = laneCount<N>();
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const LaneVectorOf<N> sample = loadLanesCount<N>(samples + i, count);
    const LaneVectorOf<N> cold = line_scan::coldSampleOf(t, loadLanesCount<N>(px + i, count),
                                                         loadLanesCount<N>(py + i, count));
    // Finite: v - v is zero (not NaN) for finite v alone.
    storeLanesCount(select(sample - sample == 0.0, sample, cold), starts + i, count);
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(TableRoots);
HWY_EXPORT(ExactSearchStarts);
HWY_EXPORT(SampleStarts);

void exactSearchStarts(const line_scan::LineTable& t, const double* lines, double* starts,
                       std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(ExactSearchStarts)(t, lines, starts, n);
}

void sampleStarts(const line_scan::LineTable& t, const double* px, const double* py,
                  const double* samples, double* starts, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(SampleStarts)(t, px, py, samples, starts, n);
}

void tableRoots(const line_scan::LineTable& t, const double* x, const double* y,
                const double* z, double stopStep, double* lines, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(TableRoots)(t, x, y, z, stopStep, lines, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
