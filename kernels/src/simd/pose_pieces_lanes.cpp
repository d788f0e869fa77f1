// The pose table's pieces (pose_pieces.h) as SIMD lanes. The values and slopes: each point's
// piece by its rows, a vector of components at a time (a piece's rows are contiguous, so
// loads, not gathers), in poseValueOf's and poseSlopeOf's order of operations, then into the
// SoA outputs (four points by a transpose in registers on four lanes, AVX2; elsewhere through
// memory); the rotation from the quaternions across points.
// The pieces' index: a lane a point, its bucket and walk by gathers. No FMA (as every lane
// file): every target gives the one-point bits and pieces.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/pose_pieces_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lanes.h"
#include "simd/quat_matrix-inl.h"
#include "simd/transpose-inl.h"

#include <swath/pose_pieces.h>
#include <swath/simd_target.h>

#include <algorithm>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// A point's x = (line - centre) invHalf in its piece, squared and to the fourth, as vectors:
/// where both parts' Estrin schemes start.
template <class D>
struct PowersOf {
  hn::Vec<D> x, x2, x4;
};

template <class D>
HWY_INLINE PowersOf<D> PowersAt(D d, const line_scan::PosePiece& p, double line) {
  const double x = (line - p.centre) * p.invHalf;
  const double x2 = x * x;
  return {hn::Set(d, x), hn::Set(d, x2), hn::Set(d, x2 * x2)};
}

/// The slopes of one point, components [c, c + Lanes(d)): poseSlopeOf's operations.
template <class D>
HWY_INLINE hn::Vec<D> SlopePart(D d, const line_scan::PosePiece& p, double line, std::size_t c) {
  const PowersOf<D> t = PowersAt(d, p, line);
  const auto row = [&](int j) { return hn::Load(d, p.slope[j] + c); };
  const auto low = hn::Add(hn::Add(row(0), hn::Mul(row(1), t.x)),
                           hn::Mul(t.x2, hn::Add(row(2), hn::Mul(row(3), t.x))));
  const auto high = hn::Add(hn::Add(row(4), hn::Mul(row(5), t.x)), hn::Mul(t.x2, row(6)));
  return hn::Add(low, hn::Mul(t.x4, high));
}

/// The values of one point, components [c, c + Lanes(d)): poseValueOf's operations.
template <class D>
HWY_INLINE hn::Vec<D> ValuePart(D d, const line_scan::PosePiece& p, double line, std::size_t c) {
  const PowersOf<D> t = PowersAt(d, p, line);
  const auto row = [&](int j) { return hn::Load(d, p.coefficient[j] + c); };
  const auto low =
      hn::Add(hn::Mul(row(1), t.x), hn::Mul(t.x2, hn::Add(row(2), hn::Mul(row(3), t.x))));
  const auto high = hn::Add(hn::Add(row(4), hn::Mul(row(5), t.x)),
                            hn::Mul(t.x2, hn::Add(row(6), hn::Mul(row(7), t.x))));
  return hn::Add(row(0), hn::Add(low, hn::Mul(t.x4, high)));
}

/// The components of points [i, i + n) by `part` (ValuePart or SlopePart) into column[c],
/// c < 7.
template <class Part>
HWY_INLINE void ComponentsToColumns(const line_scan::PosePiece* HWY_RESTRICT pieces,
                                    const std::size_t* HWY_RESTRICT piece,
                                    const double* HWY_RESTRICT line, double* const column[7],
                                    std::size_t n, const Part& part) {
  using Piece = line_scan::PosePiece;
  constexpr std::size_t kStride = Piece::kStride;
  std::size_t i = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<double> d;
  if constexpr (hn::MaxLanes(d) == 4) {
    // Four points: their rows of components 0 to 3 and 4 to 7, transposed in registers into
    // a vector a component.
    for (; i + 4 <= n; i += 4) {
      hn::Vec<decltype(d)> rows[2][4];
      for (std::size_t k = 0; k < 4; ++k) {
        const Piece& p = pieces[piece[i + k]];
        rows[0][k] = part(d, p, line[i + k], 0);
        rows[1][k] = part(d, p, line[i + k], 4);
      }
      hn::Vec<decltype(d)> v[2][4];
      Transpose4(d, rows[0][0], rows[0][1], rows[0][2], rows[0][3], v[0]);
      Transpose4(d, rows[1][0], rows[1][1], rows[1][2], rows[1][3], v[1]);
      for (int c = 0; c < 7; ++c) hn::StoreU(v[c / 4][c % 4], d, column[c] + i);
    }
  }
#endif
  // Elsewhere (and the last points): at most a row of components a vector (a 512-bit one
  // holds the whole row), through memory.
  const hn::CappedTag<double, kStride> dr;
  const std::size_t lanes = hn::Lanes(dr);
  constexpr std::size_t kBlock = 16;
  HWY_ALIGN double rows[kBlock][kStride];
  for (; i < n; i += kBlock) {
    const std::size_t count = std::min(kBlock, n - i);
    for (std::size_t k = 0; k < count; ++k) {
      const Piece& p = pieces[piece[i + k]];
      for (std::size_t c = 0; c < kStride; c += lanes) {
        hn::Store(part(dr, p, line[i + k], c), dr, rows[k] + c);
      }
    }
    for (int c = 0; c < 7; ++c) {
      for (std::size_t k = 0; k < count; ++k) column[c][i + k] = rows[k][c];
    }
  }
}

HWY_ATTR void Poses(const line_scan::PosePiece* HWY_RESTRICT pieces,
                    const std::size_t* HWY_RESTRICT piece, const double* HWY_RESTRICT line,
                    const line_scan::PosesWithSlopesOut& out, std::size_t n) {
  double* const values[7] = {out.c[0], out.c[1], out.c[2], out.q[0],
                             out.q[1], out.q[2], out.q[3]};
  double* const slopes[7] = {out.dc[0], out.dc[1], out.dc[2], out.dq[0],
                             out.dq[1], out.dq[2], out.dq[3]};
  ComponentsToColumns(pieces, piece, line, values, n,
                      [](auto d, const line_scan::PosePiece& p, double l, std::size_t c) {
                        return ValuePart(d, p, l, c);
                      });
  ComponentsToColumns(pieces, piece, line, slopes, n,
                      [](auto d, const line_scan::PosePiece& p, double l, std::size_t c) {
                        return SlopePart(d, p, l, c);
                      });
  // The rotations across points, from the quaternions just stored; the last vector through
  // buffers whose padding repeats the last point.
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  HWY_ALIGN double from[4][HWY_MAX_BYTES / sizeof(double)];
  HWY_ALIGN double to[9][HWY_MAX_BYTES / sizeof(double)];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    hn::Vec<decltype(d)> q[4], r[9];
    if (count == lanes) {
      for (int c = 0; c < 4; ++c) q[c] = hn::LoadU(d, out.q[c] + i);
    } else {
      for (int c = 0; c < 4; ++c) {
        for (std::size_t k = 0; k < lanes; ++k) from[c][k] = out.q[c][i + std::min(k, count - 1)];
        q[c] = hn::Load(d, from[c]);
      }
    }
    MatrixFromQuat(d, q, r);
    if (count == lanes) {
      for (int c = 0; c < 9; ++c) hn::StoreU(r[c], d, out.r[c] + i);
    } else {
      for (int c = 0; c < 9; ++c) {
        hn::Store(r[c], d, to[c]);
        std::copy(to[c], to[c] + count, out.r[c] + i);
      }
    }
  }
}

HWY_ATTR void PoseSlopes(const line_scan::PosePiece* HWY_RESTRICT pieces,
                         const std::size_t* HWY_RESTRICT piece, const double* HWY_RESTRICT line,
                         const line_scan::PoseSlopesOut& out, std::size_t n) {
  double* const slopes[7] = {out.dc[0], out.dc[1], out.dc[2], out.dq[0],
                             out.dq[1], out.dq[2], out.dq[3]};
  ComponentsToColumns(pieces, piece, line, slopes, n,
                      [](auto d, const line_scan::PosePiece& p, double l, std::size_t c) {
                        return SlopePart(d, p, l, c);
                      });
}

HWY_ATTR void LocatePieces(const line_scan::PosePieceIndex& index,
                           const double* HWY_RESTRICT line, std::size_t* HWY_RESTRICT piece,
                           std::size_t n) {
  const hn::ScalableTag<double> d;
  const hn::RebindToSigned<decltype(d)> di;
  using Vi = hn::Vec<decltype(di)>;
  const std::size_t lanes = hn::Lanes(d);
  static_assert(sizeof(std::size_t) == sizeof(std::int64_t));
  const auto* buckets = reinterpret_cast<const std::int64_t*>(index.bucketPiece);
  const auto first = hn::Set(d, index.firstLine);
  const auto perLine = hn::Set(d, index.bucketsPerLine);
  const auto lastBucket = hn::Set(d, static_cast<double>(index.buckets - 1));
  // Whole numbers below 2^52 to integers by their bits (AVX2 converts no doubles to int64).
  const auto shift = hn::Set(d, 4503599627370496.0);
  const Vi shiftBits = hn::BitCast(di, shift);
  const Vi one = hn::Set(di, 1);
  const Vi lastPiece = hn::Set(di, static_cast<std::int64_t>(index.pieces) - 1);
  HWY_ALIGN double lines[HWY_MAX_BYTES / sizeof(double)];
  HWY_ALIGN std::int64_t found[HWY_MAX_BYTES / sizeof(double)];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    // Padding lanes repeat the last point.
    for (std::size_t k = 0; k < lanes; ++k) lines[k] = line[i + std::min(k, count - 1)];
    const auto l = hn::Load(d, lines);
    const auto at = hn::Mul(hn::Sub(l, first), perLine);
    // locatePiece's min(at, last bucket) where at > 0, else bucket 0 (NaN too).
    const auto bucket = hn::IfThenElseZero(hn::Gt(at, hn::Zero(d)), hn::Min(at, lastBucket));
    const Vi b = hn::Sub(hn::BitCast(di, hn::Add(hn::Trunc(bucket), shift)), shiftBits);
    Vi p = hn::GatherIndex(di, buckets, b);
    for (;;) {
      const auto down = hn::And(hn::RebindMask(d, hn::Gt(p, hn::Zero(di))),
                                hn::Lt(l, hn::GatherIndex(d, index.begins, p)));
      if (hn::AllFalse(d, down)) break;
      p = hn::Sub(p, hn::IfThenElseZero(hn::RebindMask(di, down), one));
    }
    for (;;) {
      const Vi next = hn::Min(hn::Add(p, one), lastPiece);
      const auto up = hn::AndNot(hn::Lt(l, hn::GatherIndex(d, index.begins, next)),
                                 hn::RebindMask(d, hn::Lt(p, lastPiece)));
      if (hn::AllFalse(d, up)) break;
      p = hn::Add(p, hn::IfThenElseZero(hn::RebindMask(di, up), one));
    }
    hn::Store(p, di, found);
    for (std::size_t k = 0; k < count; ++k) piece[i + k] = static_cast<std::size_t>(found[k]);
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(Poses);
HWY_EXPORT(PoseSlopes);
HWY_EXPORT(LocatePieces);

void locatePieces(const line_scan::PosePieceIndex& index, const double* line, std::size_t* piece,
                  std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(LocatePieces)(index, line, piece, n);
}

void poses(const line_scan::PosePiece* pieces, const std::size_t* piece, const double* line,
           const line_scan::PosesWithSlopesOut& out, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(Poses)(pieces, piece, line, out, n);
}

void poseSlopes(const line_scan::PosePiece* pieces, const std::size_t* piece, const double* line,
                const line_scan::PoseSlopesOut& out, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(PoseSlopes)(pieces, piece, line, out, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
