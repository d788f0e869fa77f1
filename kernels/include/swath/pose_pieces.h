#pragma once
/// The line scanner's pose as piecewise polynomials of the image line (the engine's
/// PoseTable, line_scan_projector.h): one piece's coefficients, and the pose's line
/// derivatives of many points, each in its own piece (the cold groundToImage's slopes).

#include <algorithm>
#include <cstddef>

namespace swath::line_scan {

/// One piece: the pose's seven components (position x, y, z; quaternion x, y, z, w) as
/// polynomials of degree kDegree in x = (line - centre) invHalf.
struct PosePiece {
  static constexpr int kDegree = 7;
  static constexpr int kComponents = 7;
  /// Stored per coefficient: the components and a zero, a row of one cache line.
  static constexpr int kStride = 8;
  double begin = 0.0;    ///< first line
  double centre = 0.0;   ///< of [begin, next piece's begin]
  double invHalf = 1.0;  ///< 2 / width
  /// coefficient[k][c]: of x^k, component c. Rows of a cache line each, so that a row is
  /// one line to fetch and the vector units load it whole.
  alignas(64) double coefficient[kDegree + 1][kStride];
  /// The derivative's, per line: (k + 1) coefficient[k + 1][c] invHalf.
  alignas(64) double slope[kDegree][kStride];
};

/// The values of piece `piece` at `line`, the components c < kStride into value[c]: by
/// Estrin's scheme, a tree of depth 4 rather than Horner's chain of 7 (a warm point's solve is
/// a chain of dependent operations, this its longest link), the constant term, the large one,
/// added last. Every face keeps this order, so that the batch gives the one-point bits.
inline void poseValueOf(const PosePiece& piece, double line,
                        double value[PosePiece::kStride]) {
  static_assert(PosePiece::kDegree == 7, "the Estrin scheme below is written for degree 7");
  const double x = (line - piece.centre) * piece.invHalf;
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const auto& a = piece.coefficient;
  for (int c = 0; c < PosePiece::kStride; ++c) {
    const double low = a[1][c] * x + x2 * (a[2][c] + a[3][c] * x);
    const double high = (a[4][c] + a[5][c] * x) + x2 * (a[6][c] + a[7][c] * x);
    value[c] = a[0][c] + (low + x4 * high);
  }
}

/// The slopes of piece `piece` at `line`, the components c < kStride into slope[c]: by
/// Estrin's scheme, the constant term added last (PoseTable::evaluate's order, which every
/// face keeps, so that the batch gives the one-point bits).
inline void poseSlopeOf(const PosePiece& piece, double line,
                        double slope[PosePiece::kStride]) {
  const double x = (line - piece.centre) * piece.invHalf;
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const auto& d = piece.slope;
  for (int c = 0; c < PosePiece::kStride; ++c) {
    const double slopeLow = (d[0][c] + d[1][c] * x) + x2 * (d[2][c] + d[3][c] * x);
    const double slopeHigh = (d[4][c] + d[5][c] * x) + x2 * d[6][c];
    slope[c] = slopeLow + x4 * slopeHigh;
  }
}

/// Which piece holds a line: the pieces' first lines and a uniform index of buckets of lines
/// (the pieces are not equally long), each bucket the piece holding its first line.
struct PosePieceIndex {
  const double* begins;  ///< the pieces' first lines, ascending
  std::size_t pieces;
  const std::size_t* bucketPiece;
  std::size_t buckets;
  double firstLine;       ///< of bucket 0
  double bucketsPerLine;  ///< 1 / the buckets' width
};

/// The piece holding `line` (clamped to the pieces; NaN: the last, as the walk goes): from
/// its bucket's piece, whose rounding may put the line a piece before or after it, a walk.
inline std::size_t locatePiece(const PosePieceIndex& index, double line) {
  const double at = (line - index.firstLine) * index.bucketsPerLine;
  // NaN compares false: bucket 0, as the clamp to the first piece.
  std::size_t i = at > 0.0 ? index.bucketPiece[static_cast<std::size_t>(std::min(
                                 at, static_cast<double>(index.buckets - 1)))]
                           : 0;
  while (i > 0 && line < index.begins[i]) --i;
  while (i + 1 < index.pieces && !(line < index.begins[i + 1])) ++i;
  return i;
}

/// locatePiece of lines k < n into piece[k], lanes of points by gathers.
void locatePiecesBatch(const PosePieceIndex& index, const double* line, std::size_t* piece,
                       std::size_t n);

/// The position's and the quaternion's line derivatives of many points, SoA.
struct PoseSlopesOut {
  double* dc[3];
  double* dq[4];
};

/// The poses of many points, SoA: position c, quaternion q (x, y, z, w), the body-from-sensor
/// matrix r (row-major, matrixFromQuat of q: pose_interpolation.h) and the line derivatives.
struct PosesWithSlopesOut {
  double* c[3];
  double* q[4];
  double* r[9];
  double* dc[3];
  double* dq[4];
};

/// poseValueOf, poseSlopeOf and matrixFromQuat of pieces[piece[k]] at line[k] for k < n (the
/// engine's PoseTable::evaluate), by each piece's rows as vectors.
void posesBatch(const PosePiece* pieces, const std::size_t* piece, const double* line,
                const PosesWithSlopesOut& out, std::size_t n);

/// poseSlopeOf(pieces[piece[k]], line[k]) for k < n, by each piece's rows as vectors.
void poseSlopesBatch(const PosePiece* pieces, const std::size_t* piece, const double* line,
                     const PoseSlopesOut& out, std::size_t n);

}  // namespace swath::line_scan
