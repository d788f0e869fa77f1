// The pose table's pieces (pose_pieces.h): the value is a piece's polynomial and the slope its
// derivative in the line, and under every SIMD target the one-point functions' bits (values,
// slopes, rotations) for many points in many pieces; the index finds the piece that holds a
// line (the last that begins at or before it, the first for lines before the table, the last
// for NaN), lanes as one point.
#include <gtest/gtest.h>
#include <swath/pose_interpolation.h>
#include <swath/pose_pieces.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath::line_scan {
namespace {

using test::sameBits;

/// Random pieces of width 4 to 12 lines, each with its slope rows from its coefficients.
std::vector<PosePiece> randomPieces(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<PosePiece> pieces(n);
  double begin = -40.0;
  for (PosePiece& p : pieces) {
    const double width = 8.0 + 4.0 * unit(random);
    p.begin = begin;
    p.centre = begin + 0.5 * width;
    p.invHalf = 2.0 / width;
    begin += width;
    for (int k = 0; k <= PosePiece::kDegree; ++k) {
      for (int c = 0; c < PosePiece::kStride; ++c) {
        p.coefficient[k][c] = c < PosePiece::kComponents ? std::pow(10.0, 3 - k) * unit(random)
                                                          : 0.0;
      }
    }
    for (int k = 0; k < PosePiece::kDegree; ++k) {
      for (int c = 0; c < PosePiece::kStride; ++c) {
        p.slope[k][c] = (k + 1) * p.coefficient[k + 1][c] * p.invHalf;
      }
    }
  }
  return pieces;
}

TEST(PosePieces, SlopeIsTheLineDerivativeOfThePiecesPolynomial) {
  const std::vector<PosePiece> pieces = randomPieces(20, 3);
  for (const PosePiece& p : pieces) {
    for (const double at : {-1.0, -0.3, 0.0, 0.6, 1.0}) {
      const double line = p.centre + at / p.invHalf;
      double slope[PosePiece::kStride];
      poseSlopeOf(p, line, slope);
      for (int c = 0; c < PosePiece::kComponents; ++c) {
        // d/dline of sum a_k x^k, x = (line - centre) invHalf, in long double.
        long double derivative = 0.0L, power = 1.0L;
        const long double x = (static_cast<long double>(line) - p.centre) * p.invHalf;
        for (int k = 1; k <= PosePiece::kDegree; ++k) {
          derivative += k * static_cast<long double>(p.coefficient[k][c]) * power * p.invHalf;
          power *= x;
        }
        EXPECT_NEAR(static_cast<double>(derivative), slope[c],
                    1e-13 * (1.0 + std::abs(static_cast<double>(derivative))))
            << c;
      }
      EXPECT_EQ(slope[PosePiece::kComponents], 0.0);
    }
  }
}

TEST(PosePieces, ValueIsThePiecesPolynomial) {
  const std::vector<PosePiece> pieces = randomPieces(20, 5);
  for (const PosePiece& p : pieces) {
    for (const double at : {-1.0, -0.3, 0.0, 0.6, 1.0}) {
      const double line = p.centre + at / p.invHalf;
      double value[PosePiece::kStride];
      poseValueOf(p, line, value);
      const long double x = (static_cast<long double>(line) - p.centre) * p.invHalf;
      for (int c = 0; c < PosePiece::kComponents; ++c) {
        long double sum = 0.0L, power = 1.0L;
        for (int k = 0; k <= PosePiece::kDegree; ++k) {
          sum += static_cast<long double>(p.coefficient[k][c]) * power;
          power *= x;
        }
        EXPECT_NEAR(static_cast<double>(sum), value[c],
                    1e-13 * (1.0 + std::abs(static_cast<double>(sum))))
            << c;
      }
    }
  }
}

TEST(PosePieces, PosesBatchGivesTheOnePointBitsUnderEveryTarget) {
  const std::vector<PosePiece> pieces = randomPieces(23, 12);
  std::mt19937_64 random(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 203;
  std::vector<std::size_t> piece(n);
  std::vector<double> line(n);
  for (std::size_t k = 0; k < n; ++k) {
    piece[k] = static_cast<std::size_t>(random() % pieces.size());
    line[k] = pieces[piece[k]].centre + 1.2 * unit(random) / pieces[piece[k]].invHalf;
  }
  test::forEachSimdTarget([&](const std::string&) {
    for (const std::size_t count : {n, std::size_t{0}, std::size_t{1}, std::size_t{6}}) {
      const auto columns = [&](int m) {
        return std::vector<std::vector<double>>(m, std::vector<double>(count, 7.0));
      };
      auto c = columns(3), q = columns(4), r = columns(9), dc = columns(3), dq = columns(4);
      PosesWithSlopesOut out{};
      for (int j = 0; j < 3; ++j) out.c[j] = c[j].data(), out.dc[j] = dc[j].data();
      for (int j = 0; j < 4; ++j) out.q[j] = q[j].data(), out.dq[j] = dq[j].data();
      for (int j = 0; j < 9; ++j) out.r[j] = r[j].data();
      posesBatch(pieces.data(), piece.data(), line.data(), out, count);
      for (std::size_t k = 0; k < count; ++k) {
        double value[PosePiece::kStride], slope[PosePiece::kStride], matrix[9];
        poseValueOf(pieces[piece[k]], line[k], value);
        poseSlopeOf(pieces[piece[k]], line[k], slope);
        matrixFromQuat(value + 3, matrix);
        for (int j = 0; j < 3; ++j) {
          ASSERT_TRUE(sameBits(value[j], c[j][k])) << k;
          ASSERT_TRUE(sameBits(slope[j], dc[j][k])) << k;
        }
        for (int j = 0; j < 4; ++j) {
          ASSERT_TRUE(sameBits(value[3 + j], q[j][k])) << k;
          ASSERT_TRUE(sameBits(slope[3 + j], dq[j][k])) << k;
        }
        for (int j = 0; j < 9; ++j) ASSERT_TRUE(sameBits(matrix[j], r[j][k])) << k << " " << j;
      }
    }
  });
}

TEST(PosePieces, BatchGivesTheOnePointBitsUnderEveryTarget) {
  const std::vector<PosePiece> pieces = randomPieces(37, 8);
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 301;
  std::vector<std::size_t> piece(n);
  std::vector<double> line(n);
  for (std::size_t k = 0; k < n; ++k) {
    piece[k] = static_cast<std::size_t>(random() % pieces.size());
    // Inside the piece and a little beyond it, at its ends.
    line[k] = pieces[piece[k]].centre + 1.2 * unit(random) / pieces[piece[k]].invHalf;
  }
  line[3] = pieces[piece[3]].begin;
  test::forEachSimdTarget([&](const std::string&) {
    for (const std::size_t count : {n, std::size_t{0}, std::size_t{1}, std::size_t{17}}) {
      std::vector<std::vector<double>> dc(3, std::vector<double>(count, 7.0)),
          dq(4, std::vector<double>(count, 7.0));
      poseSlopesBatch(pieces.data(), piece.data(), line.data(),
                      {{dc[0].data(), dc[1].data(), dc[2].data()},
                       {dq[0].data(), dq[1].data(), dq[2].data(), dq[3].data()}},
                      count);
      for (std::size_t k = 0; k < count; ++k) {
        double slope[PosePiece::kStride];
        poseSlopeOf(pieces[piece[k]], line[k], slope);
        for (int c = 0; c < 3; ++c) ASSERT_TRUE(sameBits(slope[c], dc[c][k])) << k;
        for (int c = 0; c < 4; ++c) ASSERT_TRUE(sameBits(slope[3 + c], dq[c][k])) << k;
      }
    }
  });
}

/// Buckets of lines over [pieces' first begin, end], four a piece, as the engine's PoseTable
/// builds them.
struct Index {
  std::vector<double> begins;
  std::vector<std::size_t> bucketPiece;
  PosePieceIndex view;
  Index(const std::vector<PosePiece>& pieces, double end) {
    for (const PosePiece& p : pieces) begins.push_back(p.begin);
    const std::size_t buckets = 4 * pieces.size();
    const double width = (end - begins.front()) / static_cast<double>(buckets);
    std::size_t piece = 0;
    for (std::size_t b = 0; b < buckets; ++b) {
      const double line = begins.front() + static_cast<double>(b) * width;
      while (piece + 1 < begins.size() && !(line < begins[piece + 1])) ++piece;
      bucketPiece.push_back(piece);
    }
    view = {begins.data(), begins.size(), bucketPiece.data(), buckets, begins.front(),
            1.0 / width};
  }
};

TEST(PosePieces, IndexFindsThePieceThatHoldsTheLineUnderEveryTarget) {
  const std::vector<PosePiece> pieces = randomPieces(61, 4);
  const double end = pieces.back().begin + 2.0 / pieces.back().invHalf;
  const Index index(pieces, end);
  std::mt19937_64 random(30);
  std::uniform_real_distribution<double> within(pieces.front().begin - 20.0, end + 20.0);
  std::vector<double> line;
  for (int k = 0; k < 400; ++k) line.push_back(within(random));
  for (const PosePiece& p : pieces) {
    line.push_back(p.begin);
    line.push_back(std::nextafter(p.begin, -1e9));
  }
  line.push_back(end);
  line.push_back(std::numeric_limits<double>::quiet_NaN());
  line.push_back(std::numeric_limits<double>::infinity());
  line.push_back(-std::numeric_limits<double>::infinity());
  const std::size_t n = line.size();
  std::vector<std::size_t> expected(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (pieces[i].begin <= line[k]) expected[k] = i;
    }
    // NaN: the walk, which stops at a line below the next piece's begin, reaches the last.
    if (std::isnan(line[k])) expected[k] = pieces.size() - 1;
    ASSERT_EQ(expected[k], locatePiece(index.view, line[k])) << k << " " << line[k];
  }
  test::forEachSimdTarget([&](const std::string&) {
    for (const std::size_t count : {n, std::size_t{0}, std::size_t{1}, std::size_t{5}}) {
      std::vector<std::size_t> piece(count, 999);
      locatePiecesBatch(index.view, line.data(), piece.data(), count);
      for (std::size_t k = 0; k < count; ++k) ASSERT_EQ(expected[k], piece[k]) << k;
    }
  });
}

}  // namespace
}  // namespace swath::line_scan
