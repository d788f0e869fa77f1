// The pose of pose_interpolation.h as SIMD lanes across points: each lane's order-8 Lagrange
// stencil (the same products in the same order; the lower orders near the grid's ends, lane by
// lane, by the scalar face's stencilAt and combine), the quaternion's matrix, and the look of a
// focal-plane point through each lane's matrix. No FMA (as every lane file), so every target
// gives the scalar face's bits. A vector with a non-finite time, and grids of fewer than eight
// nodes, run the scalar face.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/pose_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/pose_batch.h>
#include <swath/simd_target.h>

#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// An order-8 stencil per lane: its first node and the eight weights (in memory: each is read
/// as an operand where it is used, rather than spilled and reloaded by the register allocator).
struct Stencil8 {
  Vd firstNode;
  HWY_ALIGN double weight[8][kMaxLanes];
};

/// stencilAt's order-8 case on every lane; `interior` says on which lanes it is stencilAt's
/// (the others, near an end of the grid or where the grid caps the order, take another: their
/// window is clamped into the grid, so that the loads stay inside it, and FixLanes replaces
/// their values). False when the grid has fewer than eight nodes.
HWY_INLINE bool Stencil8At(Dd d, const LagrangeGrid& g, Vd time, Stencil8& s,
                           hn::Mask<Dd>& interior) {
  if (g.nodes < 8) return false;
  const Vd f = hn::Div(hn::Sub(time, hn::Set(d, g.t0)), hn::Set(d, g.dt));
  // clampedIndex: clamped, then truncated (the caller keeps non-finite times out).
  const Vd top = hn::Set(d, static_cast<double>(g.nodes - 2));
  Vd clamped = hn::IfThenElse(hn::Lt(f, top), f, top);
  const Vd zero = hn::Zero(d);
  clamped = hn::IfThenElse(hn::Gt(clamped, zero), clamped, zero);
  const Vd index = hn::Trunc(clamped);
  const Vd lowest = hn::Set(d, 3.0);
  const Vd highest = hn::Set(d, static_cast<double>(g.nodes - 5));
  interior = hn::And(hn::Ge(index, lowest), hn::Le(index, highest));
  if (g.orderLimit < 8) interior = hn::And(interior, hn::Lt(index, zero));  // none
  const Vd tau = hn::Sub(f, index);
  // lagrangeWeights<8>: nodes -3 ... 4.
  Vd before[8];
  Vd after[8];
  before[0] = hn::Set(d, 1.0);
  for (int j = 1; j < 8; ++j) {
    before[j] = hn::Mul(before[j - 1], hn::Sub(tau, hn::Set(d, static_cast<double>(j - 4))));
  }
  after[7] = hn::Set(d, 1.0);
  for (int j = 6; j >= 0; --j) {
    after[j] = hn::Mul(after[j + 1], hn::Sub(tau, hn::Set(d, static_cast<double>(j - 2))));
  }
  const double* reciprocal = kLagrangeReciprocals.value[3];
  for (int j = 0; j < 8; ++j) {
    hn::Store(hn::Mul(hn::Mul(before[j], after[j]), hn::Set(d, reciprocal[j])), d, s.weight[j]);
  }
  s.firstNode = hn::Sub(hn::Min(hn::Max(index, lowest), highest), lowest);
  return true;
}

/// The values at whole-number offsets (below 2^52) by a bit cast (as lane_vector-inl.h's
/// gatherOf).
HWY_INLINE Vd GatherAt(Dd d, const double* values, Vd offset) {
  const hn::RebindToSigned<Dd> di;
  const Vd shift = hn::Set(d, 4503599627370496.0);  // 2^52
  const auto index = hn::Sub(hn::BitCast(di, hn::Add(offset, shift)), hn::BitCast(di, shift));
  return hn::GatherIndex(d, values, index);
}

/// The stencil's values from `m` on, across lanes: v[u] holds, lane by lane, the (m + u)-th of
/// the 8 N values (node (m + u) / N, component (m + u) % N) from each lane's first node, for u
/// below the group's size (the lanes, or one where they gather). Two and four lanes load each
/// lane's values as contiguous rows and transpose them (a gather loads element by element, and
/// each lane's values are adjacent in memory); other widths gather.
template <int N>
struct StencilRows {
#if HWY_TARGET != HWY_SCALAR  // one lane: no shuffles
  static constexpr std::size_t kLanes = hn::MaxLanes(Dd());
  static constexpr int kGroup = kLanes == 4 || kLanes == 2 ? static_cast<int>(kLanes) : 1;
#else
  static constexpr int kGroup = 1;
#endif

  StencilRows(Dd d, Vd firstNode, const double* values) : values_(values) {
    if constexpr (kGroup > 1) {
      HWY_ALIGN double first[kMaxLanes];
      hn::Store(firstNode, d, first);
      // Signed: the unsigned conversion takes a comparison and a branch a lane.
      for (int k = 0; k < kGroup; ++k) row_[k] = values + static_cast<std::int64_t>(first[k]) * N;
    } else {
      first_ = hn::Mul(firstNode, hn::Set(d, static_cast<double>(N)));
    }
  }

  HWY_INLINE void load(Dd d, int m, Vd v[]) const {
#if HWY_TARGET != HWY_SCALAR
    if constexpr (kGroup == 4) {
      const Vd a = hn::LoadU(d, row_[0] + m), b = hn::LoadU(d, row_[1] + m);
      const Vd c = hn::LoadU(d, row_[2] + m), e = hn::LoadU(d, row_[3] + m);
      const Vd ab0 = hn::InterleaveLower(d, a, b), ab1 = hn::InterleaveUpper(d, a, b);
      const Vd ce0 = hn::InterleaveLower(d, c, e), ce1 = hn::InterleaveUpper(d, c, e);
      v[0] = hn::ConcatLowerLower(d, ce0, ab0);
      v[1] = hn::ConcatLowerLower(d, ce1, ab1);
      v[2] = hn::ConcatUpperUpper(d, ce0, ab0);
      v[3] = hn::ConcatUpperUpper(d, ce1, ab1);
      return;
    } else if constexpr (kGroup == 2) {
      const Vd a = hn::LoadU(d, row_[0] + m), b = hn::LoadU(d, row_[1] + m);
      v[0] = hn::InterleaveLower(d, a, b);
      v[1] = hn::InterleaveUpper(d, a, b);
      return;
    }
#endif
    v[0] = GatherAt(d, values_, hn::Add(first_, hn::Set(d, static_cast<double>(m))));
  }

 private:
  const double* values_;
  const double* row_[4] = {};
  Vd first_;
};

/// combine<N>: out[c] = sum_j weight_j value_{first + j, c}, in increasing j; each group of
/// values is used as it is loaded, so that few vectors are live (the unrolled loops make every
/// index a constant).
template <int N>
HWY_INLINE void Combine8(Dd d, const Stencil8& s, const double* values, Vd out[N]) {
  using Rows = StencilRows<N>;
  constexpr int kGroup = Rows::kGroup;
  const Rows rows(d, s.firstNode, values);
#pragma GCC unroll 32
  for (int m = 0; m < 8 * N; m += kGroup) {
    Vd v[kGroup];
    rows.load(d, m, v);
#pragma GCC unroll 4
    for (int u = 0; u < kGroup; ++u) {
      const int j = (m + u) / N, c = (m + u) % N;
      const Vd w = hn::Load(d, s.weight[j]);
      out[c] = j == 0 ? hn::Mul(w, v[u]) : hn::Add(out[c], hn::Mul(w, v[u]));
    }
  }
}

/// The lanes outside `interior` of out: stencilAt and combine<N>, the scalar face, lane by
/// lane (their order is not 8).
template <int N>
HWY_INLINE void FixLanes(Dd d, const LagrangeGrid& g, const double* laneTimes,
                         hn::Mask<Dd> interior, const double* values, Vd out[N]) {
  const std::size_t lanes = hn::Lanes(d);
  HWY_ALIGN double flags[kMaxLanes];
  HWY_ALIGN double lane[N][kMaxLanes];
  hn::Store(hn::IfThenElseZero(interior, hn::Set(d, 1.0)), d, flags);
  for (int c = 0; c < N; ++c) hn::Store(out[c], d, lane[c]);
  for (std::size_t k = 0; k < lanes; ++k) {
    if (flags[k] != 0.0) continue;
    double v[N];
    combine<N>(stencilAt(g, laneTimes[k]), values, v);
    for (int c = 0; c < N; ++c) lane[c][k] = v[c];
  }
  for (int c = 0; c < N; ++c) out[c] = hn::Load(d, lane[c]);
}

/// matrixFromQuat, term for term.
HWY_INLINE void MatrixFromQuat(Dd d, const Vd q[4], Vd r[9]) {
  const Vd x = q[0], y = q[1], z = q[2], w = q[3];
  const Vd xx = hn::Mul(x, x), yy = hn::Mul(y, y), zz = hn::Mul(z, z), ww = hn::Mul(w, w);
  const Vd inv = hn::Div(hn::Set(d, 1.0), hn::Add(hn::Add(hn::Add(xx, yy), zz), ww));
  const Vd two = hn::Set(d, 2.0);
  const auto twice = [&](Vd v) { return hn::Mul(hn::Mul(two, v), inv); };
  r[0] = hn::Mul(hn::Add(hn::Sub(hn::Sub(xx, yy), zz), ww), inv);
  r[1] = twice(hn::Sub(hn::Mul(x, y), hn::Mul(z, w)));
  r[2] = twice(hn::Add(hn::Mul(x, z), hn::Mul(y, w)));
  r[3] = twice(hn::Add(hn::Mul(x, y), hn::Mul(z, w)));
  r[4] = hn::Mul(hn::Add(hn::Sub(hn::Add(hn::Neg(xx), yy), zz), ww), inv);
  r[5] = twice(hn::Sub(hn::Mul(y, z), hn::Mul(x, w)));
  r[6] = twice(hn::Sub(hn::Mul(x, z), hn::Mul(y, w)));
  r[7] = twice(hn::Add(hn::Mul(y, z), hn::Mul(x, w)));
  r[8] = hn::Mul(hn::Add(hn::Add(hn::Sub(hn::Neg(xx), yy), zz), ww), inv);
}

void InterpolatePoses(const PoseEphemeris& e, const double* HWY_RESTRICT times,
                      const PosesOut& out, std::size_t n) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  const bool keepQuats = out.q[0] != nullptr;
  auto scalarAt = [&](std::size_t k) {
    double c[3], q[4], r[9];
    interpolatePose(e, times[k], c, q, r);
    for (int i = 0; i < 3; ++i) out.c[i][k] = c[i];
    for (int j = 0; j < 9; ++j) out.r[j][k] = r[j];
    if (keepQuats) {
      for (int j = 0; j < 4; ++j) out.q[j][k] = q[j];
    }
  };
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    const Vd t = hn::LoadU(d, times + i);
    // The pixels of one image line share its time (a row of an ortho grid): a group whose
    // times all have the previous point's bits (not merely its value: -0 and 0) takes that
    // point's pose.
    const hn::RebindToUnsigned<Dd> du;
    if (i > 0 && hn::AllTrue(du, hn::Eq(hn::BitCast(du, t),
                                        hn::BitCast(du, hn::Set(d, times[i - 1]))))) {
      for (int k = 0; k < 3; ++k) hn::StoreU(hn::Set(d, out.c[k][i - 1]), d, out.c[k] + i);
      for (int j = 0; j < 9; ++j) hn::StoreU(hn::Set(d, out.r[j][i - 1]), d, out.r[j] + i);
      if (keepQuats) {
        for (int j = 0; j < 4; ++j) hn::StoreU(hn::Set(d, out.q[j][i - 1]), d, out.q[j] + i);
      }
      continue;
    }
    Stencil8 sp, ownQuatStencil;
    hn::Mask<Dd> positionsInterior, quatsInterior;
    const bool vectorised =
        hn::AllTrue(d, hn::IsFinite(t)) &&
        Stencil8At(d, e.positionGrid, t, sp, positionsInterior) &&
        (e.sharedStencil ? (quatsInterior = positionsInterior, true)
                         : Stencil8At(d, e.quatGrid, t, ownQuatStencil, quatsInterior));
    const Stencil8& sq = e.sharedStencil ? sp : ownQuatStencil;
    if (!vectorised) {
      for (std::size_t k = i; k < i + lanes; ++k) scalarAt(k);
      continue;
    }
    Vd c[3], q[4], r[9];
    Combine8<3>(d, sp, e.positions, c);
    if (!hn::AllTrue(d, positionsInterior)) {
      FixLanes<3>(d, e.positionGrid, times + i, positionsInterior, e.positions, c);
    }
    Combine8<4>(d, sq, e.quats, q);
    if (!hn::AllTrue(d, quatsInterior)) {
      FixLanes<4>(d, e.sharedStencil ? e.positionGrid : e.quatGrid, times + i, quatsInterior,
                  e.quats, q);
    }
    MatrixFromQuat(d, q, r);
    for (int k = 0; k < 3; ++k) hn::StoreU(c[k], d, out.c[k] + i);
    for (int j = 0; j < 9; ++j) hn::StoreU(r[j], d, out.r[j] + i);
    if (keepQuats) {
      for (int j = 0; j < 4; ++j) hn::StoreU(q[j], d, out.q[j] + i);
    }
  }
  for (; i < n; ++i) scalarAt(i);
}

void BodyLooks(double zDirection, double focalLengthMm, const double* HWY_RESTRICT ux,
               const double* HWY_RESTRICT uy, const double* const* r, double* HWY_RESTRICT dirX,
               double* HWY_RESTRICT dirY, double* HWY_RESTRICT dirZ, std::size_t n) {
  const Dd d;
  const Vd zd = hn::Set(d, zDirection);
  const Vd lz = hn::Set(d, -focalLengthMm);
  const Vd one = hn::Set(d, 1.0);
  const double* const m[9] = {r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]};
  double* const dir[3] = {dirX, dirY, dirZ};
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const auto load = [&](const double* from) { return LoadCount(d, from + i, count); };
    const Vd lx = hn::Mul(hn::Neg(load(ux)), zd);
    const Vd ly = hn::Mul(hn::Neg(load(uy)), zd);
    const Vd inv = hn::Div(
        one, hn::Sqrt(hn::Add(hn::Add(hn::Mul(lx, lx), hn::Mul(ly, ly)), hn::Mul(lz, lz))));
    const Vd look[3] = {hn::Mul(lx, inv), hn::Mul(ly, inv), hn::Mul(lz, inv)};
    for (int row = 0; row < 3; ++row) {
      const Vd v = hn::Add(hn::Add(hn::Mul(load(m[3 * row]), look[0]),
                                   hn::Mul(load(m[3 * row + 1]), look[1])),
                           hn::Mul(load(m[3 * row + 2]), look[2]));
      StoreCount(d, v, dir[row] + i, count);
    }
  });
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(InterpolatePoses);
HWY_EXPORT(BodyLooks);

void interpolatePoses(const PoseEphemeris& e, const double* times, const PosesOut& out,
                      std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(InterpolatePoses)(e, times, out, n);
}

void bodyLooks(double zDirection, double focalLengthMm, const double* ux, const double* uy,
               const double* const* r, double* dirX, double* dirY, double* dirZ,
               std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(BodyLooks)(zDirection, focalLengthMm, ux, uy, r, dirX, dirY, dirZ, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
