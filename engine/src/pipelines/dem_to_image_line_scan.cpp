// The warm-started line-scanner groundToImage of the DEM-to-image pipeline
// (dem_to_image_line_scan.h).
#include "dem_to_image_line_scan.h"

#include <swath/detector_curve.h>
#include <swath/line_newton.h>
#include <swath/line_projection.h>
#include <swath/pose_pieces.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

namespace swath::dem_to_image {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Below this many rows a tile's columns are too short for lanes across its rows.
constexpr int kLeastLaneRows = 8;
/// The lanes' slots: the rows of a band, solved together a column at a time. Their arrays (45
/// doubles a slot) and the band's lines of the tile's arrays fit the L1 cache.
constexpr std::size_t kSlots = 32;

/// The last two solutions of a chain.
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
  void push(double line, double sample, std::size_t solvedPiece) {
    line2 = line1;
    sample2 = sample1;
    line1 = line;
    sample1 = sample;
    piece = solvedPiece;
  }
  void gap() {
    line2 = kNaN;
    sample2 = kNaN;
  }
  /// A new chain that starts from this one's last point.
  Chain fromLast() const {
    Chain c;
    c.line1 = line1;
    c.sample1 = sample1;
    c.piece = piece;
    return c;
  }
};

/// What every point of a tile reads and writes.
struct TileIo {
  XyzIn ground;
  std::span<const unsigned char> noHeight;
  LineSampleOut pixels;
  std::span<PointStatus> status;
};

/// Point i solved by the projector from its chain's guess, the chain moved on.
template <class M>
inline void solveFromChain(const line_scan::LineScanProjector& projector,
                           const typename M::Params& params, const TileIo& io, std::size_t i,
                           Chain& chain, line_scan::ProjectorCounters& counters) {
  if (io.noHeight[i]) {
    io.status[i] = PointStatus::invalidInput;
    chain.gap();
    return;
  }
  line_scan::ProjectorGuess g = chain.guess();
  const ImageResult p =
      projector.solve<M>(params, io.ground.x[i], io.ground.y[i], io.ground.z[i], g, counters);
  io.pixels.line[i] = p.line;
  io.pixels.sample[i] = p.sample;
  io.status[i] = p.status;
  if (p.status != PointStatus::ok) {
    chain.gap();
    return;
  }
  chain.push(g.line, g.sample, g.piece);
}

/// The first column, each point from the two above it; every row's chain then starts from
/// its first point (or the last one solved above it).
template <class M>
void firstColumn(const line_scan::LineScanProjector& projector, const typename M::Params& params,
                 const TileIo& io, std::size_t width, std::vector<Chain>& rows,
                 line_scan::ProjectorCounters& counters) {
  Chain down;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    solveFromChain<M>(projector, params, io, r * width, down, counters);
    rows[r] = down.fromLast();
  }
}

/// The other columns one row after another, two rows side by side: the two chains do not
/// depend on each other, so the processor overlaps their latencies (a point's solve is a
/// chain of dependent divisions and Horner steps).
template <class M>
void rowsByPoint(const line_scan::LineScanProjector& projector, const typename M::Params& params,
                 const TileIo& io, std::size_t width, std::vector<Chain>& rows,
                 line_scan::ProjectorCounters& counters) {
  const std::size_t height = rows.size();
  for (std::size_t r = 0; r < height; r += 2) {
    const bool pair = r + 1 < height;
    for (std::size_t c = 1; c < width; ++c) {
      solveFromChain<M>(projector, params, io, r * width + c, rows[r], counters);
      if (pair) {
        solveFromChain<M>(projector, params, io, (r + 1) * width + c, rows[r + 1], counters);
      }
    }
  }
}

/// One column's points in lanes, SoA: a slot a row whose guess the lanes can take.
struct ColumnLanes {
  // The double arrays, by name.
  enum : int {
    kLine, kSample, kX, kY, kZ, kPieceBegin, kPieceEnd, kCap,
    kC0, kC1, kC2, kQ0, kQ1, kQ2, kQ3,
    kR0, kR1, kR2, kR3, kR4, kR5, kR6, kR7, kR8,
    kDc0, kDc1, kDc2, kDq0, kDq1, kDq2, kDq3,
    kP0, kP1, kDp0, kDp1, kU0, kU1, kDu0, kDu1,
    kNextLine, kNextSample, kStep, kNextCap, kArrays
  };

  explicit ColumnLanes(std::size_t rows)
      : slots(rows), doubles(kArrays * rows), piece(rows), row(rows), seen(new bool[rows]),
        outcome(rows), active(new bool[rows]) {}
  double* array(int k) { return doubles.data() + static_cast<std::size_t>(k) * slots; }

  std::size_t slots;
  std::vector<double> doubles;
  std::vector<std::size_t> piece;
  std::vector<std::uint32_t> row;
  std::unique_ptr<bool[]> seen;
  std::vector<line_scan::LineNewtonOutcome> outcome;
  /// The slot's point still searching in this evaluation.
  std::unique_ptr<bool[]> active;
};

/// The other columns with the rows as lanes (remove-closed models: the step lanes'): per
/// column, every row's guess, then the pose table's poses (posesBatch: evaluate's bits), the
/// projections (projectAlongLinesBatch: project's bits), and in rounds the detector curves at
/// the samples (detectorCurvesBatch: curveAt's bits) and the Newton step's inner steps
/// (lineNewtonStepsBatch: newtonStepFrom's bits), each as the projector's warm solve runs
/// them for one point. A point that one evaluation does not settle, at a table's end, or
/// without a guess, is solved by the projector from the same guess: its output is solve()'s
/// in every case.
template <class M>
void rowsByLanes(const line_scan::LineScanProjector& projector, const typename M::Params& params,
                 const TileIo& io, std::size_t width, std::vector<Chain>& rows,
                 line_scan::ProjectorCounters& counters) {
  using Projector = line_scan::LineScanProjector;
  const line_scan::PoseTable& poses = projector.poses();
  const LineScanModel& model = projector.model();
  const double first = poses.firstLine(), last = poses.lastLine();
  const line_scan::LineNewtonLimits limits{first, last, Projector::kAcceptStepPx,
                                           Projector::kAcceptStepPx};
  const std::size_t height = rows.size();
  ColumnLanes lanes(std::min(height, kSlots));
  const auto a = [&](int k) { return lanes.array(k); };
  const line_scan::PosesWithSlopesOut posesOut{
      {a(ColumnLanes::kC0), a(ColumnLanes::kC1), a(ColumnLanes::kC2)},
      {a(ColumnLanes::kQ0), a(ColumnLanes::kQ1), a(ColumnLanes::kQ2), a(ColumnLanes::kQ3)},
      {a(ColumnLanes::kR0), a(ColumnLanes::kR1), a(ColumnLanes::kR2), a(ColumnLanes::kR3),
       a(ColumnLanes::kR4), a(ColumnLanes::kR5), a(ColumnLanes::kR6), a(ColumnLanes::kR7),
       a(ColumnLanes::kR8)},
      {a(ColumnLanes::kDc0), a(ColumnLanes::kDc1), a(ColumnLanes::kDc2)},
      {a(ColumnLanes::kDq0), a(ColumnLanes::kDq1), a(ColumnLanes::kDq2), a(ColumnLanes::kDq3)}};
  const line_scan::LinePosesIn posesIn{
      {posesOut.c[0], posesOut.c[1], posesOut.c[2]},
      {posesOut.r[0], posesOut.r[1], posesOut.r[2], posesOut.r[3], posesOut.r[4],
       posesOut.r[5], posesOut.r[6], posesOut.r[7], posesOut.r[8]},
      {posesOut.q[0], posesOut.q[1], posesOut.q[2], posesOut.q[3]},
      {posesOut.dc[0], posesOut.dc[1], posesOut.dc[2]},
      {posesOut.dq[0], posesOut.dq[1], posesOut.dq[2], posesOut.dq[3]}};
  const line_scan::LineProjectionsOut projections{{a(ColumnLanes::kP0), a(ColumnLanes::kP1)},
                                                  {a(ColumnLanes::kDp0), a(ColumnLanes::kDp1)},
                                                  lanes.seen.get()};
  const line_scan::LineNewtonIn stepIn{
      {a(ColumnLanes::kP0), a(ColumnLanes::kP1)},
      {a(ColumnLanes::kDp0), a(ColumnLanes::kDp1)},
      {a(ColumnLanes::kU0), a(ColumnLanes::kU1)},
      {a(ColumnLanes::kDu0), a(ColumnLanes::kDu1)},
      a(ColumnLanes::kSample),
      a(ColumnLanes::kLine),
      a(ColumnLanes::kCap),
      a(ColumnLanes::kPieceBegin),
      a(ColumnLanes::kPieceEnd)};
  const line_scan::LineNewtonOut stepOut{a(ColumnLanes::kNextLine), a(ColumnLanes::kNextSample),
                                         a(ColumnLanes::kStep), a(ColumnLanes::kNextCap),
                                         lanes.outcome.data()};
  double* const line = a(ColumnLanes::kLine);
  double* const sample = a(ColumnLanes::kSample);
  double* const x[3] = {a(ColumnLanes::kX), a(ColumnLanes::kY), a(ColumnLanes::kZ)};
  double* const pieceBegin = a(ColumnLanes::kPieceBegin);
  double* const pieceEnd = a(ColumnLanes::kPieceEnd);
  std::size_t* const piece = lanes.piece.data();
  std::uint32_t* const rowOf = lanes.row.data();
  bool* const active = lanes.active.get();
  double* const cap = a(ColumnLanes::kCap);
  // The points that go on to another evaluation, with the state the step left them.
  struct Pending {
    std::uint32_t row;
    double line, sample, cap;
    std::size_t piece;
  };
  std::vector<Pending> pending;
  pending.reserve(height);
  // Slot n of the next evaluation: the point of row r at `at` (strictly inside the table).
  const auto place = [&](std::size_t n, std::size_t r, std::size_t i, double at, double from,
                         double region, std::size_t hint) {
    rowOf[n] = static_cast<std::uint32_t>(r);
    line[n] = at;
    sample[n] = from;
    cap[n] = region;
    piece[n] = poses.locate(at, hint);
    pieceBegin[n] = poses.pieceBegin(piece[n]);
    pieceEnd[n] = poses.pieceEnd(piece[n]);
    x[0][n] = io.ground.x[i];
    x[1][n] = io.ground.y[i];
    x[2][n] = io.ground.z[i];
  };
  // The points in slots [0, n) of column c, to the end of their searches.
  const auto solveSlots = [&](std::size_t c, std::size_t n) {
    for (int evaluation = 1; n > 0; ++evaluation) {
      line_scan::posesBatch(poses.pieces(), piece, line, posesOut, n);
      line_scan::projectAlongLinesBatch(posesIn, x[0], x[1], x[2], model.tables().viewSide,
                                        projector.focalScale(), projections, n);
      pending.clear();
      // newtonStepFrom's first two inner steps on the sample, each for every slot: most
      // samples settle in the second (the row's extrapolated sample is further than
      // kAcceptStepPx from the root), so the second runs on the first's slots in place, with
      // the same projection, line and trust region, the settled ones' results ignored.
      std::size_t inner = 0;
      for (int round = 0; round < 2; ++round) {
        if (round == 1 && inner == 0) break;
        line_scan::detectorCurvesBatch(model.distortion(), model.focalPlane(), sample,
                                       a(ColumnLanes::kU0), a(ColumnLanes::kU1),
                                       a(ColumnLanes::kDu0), a(ColumnLanes::kDu1), n);
        line_scan::lineNewtonStepsBatch(stepIn, limits, stepOut, n);
        for (std::size_t k = 0; k < n; ++k) {
          if (round == 1 && !active[k]) continue;
          const std::size_t r = rowOf[k];
          const std::size_t i = r * width + c;
          const line_scan::LineNewtonOutcome o =
              lanes.seen[k] ? lanes.outcome[k] : line_scan::LineNewtonOutcome::failed;
          active[k] = false;
          if (o == line_scan::LineNewtonOutcome::converged) {
            counters.evaluations += static_cast<std::size_t>(evaluation);
            const double solvedLine = stepOut.line[k], solvedSample = stepOut.sample[k];
            io.pixels.line[i] = solvedLine;
            io.pixels.sample[i] = solvedSample;
            io.status[i] = PointStatus::ok;
            rows[r].push(solvedLine, solvedSample, piece[k]);
          } else if (o == line_scan::LineNewtonOutcome::inner && round == 0) {
            sample[k] = stepOut.sample[k];
            active[k] = true;
            ++inner;
          } else if (o == line_scan::LineNewtonOutcome::running &&
                     evaluation < Projector::kMaxWarmEvaluations &&
                     stepOut.line[k] > first && stepOut.line[k] < last) {
            pending.push_back({rowOf[k], stepOut.line[k], stepOut.sample[k], stepOut.cap[k],
                               piece[k]});
          } else {
            // Failed, outside, at a table's end, out of steps, a third inner step: solve()
            // from the same guess (the row's chain is untouched so far) repeats these
            // evaluations and goes on.
            solveFromChain<M>(projector, params, io, i, rows[r], counters);
          }
        }
      }
      n = 0;
      for (const Pending& p : pending) {
        place(n++, p.row, p.row * width + c, p.line, p.sample, p.cap, p.piece);
      }
    }
  };
  // A band of rows at a time, every column of it: the band's lines of the ground and output
  // arrays stay in the L1 cache from one column to the next.
  for (std::size_t band = 0; band < height; band += lanes.slots) {
    const std::size_t bandEnd = std::min(height, band + lanes.slots);
    for (std::size_t c = 1; c < width; ++c) {
      std::size_t n = 0;
      for (std::size_t r = band; r < bandEnd; ++r) {
        const std::size_t i = r * width + c;
        if (io.noHeight[i]) {
          io.status[i] = PointStatus::invalidInput;
          rows[r].gap();
          continue;
        }
        const line_scan::ProjectorGuess g = rows[r].guess();
        // beginNewton's clamp; at the table's ends solve() takes the end's own pose.
        const double start = std::clamp(g.line, first, last);
        if (!std::isfinite(g.sample) || !(start > first && start < last)) {
          solveFromChain<M>(projector, params, io, i, rows[r], counters);
          continue;
        }
        place(n++, r, i, start, g.sample, std::numeric_limits<double>::infinity(), g.piece);
      }
      solveSlots(c, n);
    }
  }
}

template <class M>
[[gnu::flatten]] void tileLoop(const line_scan::LineScanProjector& projector,
                               const typename M::Params& params, const TileIo& io, int width,
                               int height, line_scan::ProjectorCounters& counters) {
  if (width <= 0 || height <= 0) return;
  const auto w = static_cast<std::size_t>(width);
  std::vector<Chain> rows(static_cast<std::size_t>(height));
  firstColumn<M>(projector, params, io, w, rows, counters);
  if constexpr (M::kClosedForm == distortion::ClosedForm::remove) {
    if (height >= kLeastLaneRows) {
      rowsByLanes<M>(projector, params, io, w, rows, counters);
      return;
    }
  }
  rowsByPoint<M>(projector, params, io, w, rows, counters);
}

}  // namespace

void lineScanTile(const line_scan::LineScanProjector& projector, XyzIn ground,
                  std::span<const unsigned char> noHeight, int width, int height,
                  LineSampleOut pixels, std::span<PointStatus> status, WarmCounters& counters) {
  line_scan::ProjectorCounters c;
  const TileIo io{ground, noHeight, pixels, status};
  projector.withDistortion([&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    tileLoop<M>(projector, params, io, width, height, c);
  });
  counters.evaluations += c.evaluations;
  counters.coldStarts += c.fallbacks;
}

}  // namespace swath::dem_to_image
