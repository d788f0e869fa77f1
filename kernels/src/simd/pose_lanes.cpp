// The pose of pose_interpolation.h as SIMD lanes across points: each lane's Lagrange stencil
// (order 8 inside the grid as lanes, with the same products in the same order; the lower
// orders near its ends from stencilAt itself), its nodes as a window of eight, the
// quaternion's matrix, and the look of a focal-plane point through each lane's matrix. No FMA
// (as every lane file), so every target gives the scalar face's bits. A vector with a
// non-finite time, and grids of fewer than eight nodes, run the scalar face.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/pose_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/pose_batch.h>
#include <swath/simd_target.h>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// Each lane's stencil as a window of eight nodes: the window's first node, each slot's
/// weight, and which slots the lane's order uses (all eight in the interior of the grid; fewer
/// near its ends, or where the grid caps the order). `used` is set only where not
/// everySlotUsed.
struct StencilLanes {
  Vd window;
  Vd weight[8];
  hn::Mask<Dd> used[8];
  bool everySlotUsed;
};

/// stencilAt on every lane of `time` (finite times, also in `laneTimes`). The interior's
/// order-8 weights as lanes; a vector with a lane of another order takes every lane's stencil
/// from stencilAt itself and places it in a window inside the grid. False when the grid has
/// fewer than eight nodes (no window fits).
HWY_INLINE bool StencilLanesAt(Dd d, const LagrangeGrid& g, Vd time, const double* laneTimes,
                               StencilLanes& s) {
  if (g.nodes < 8) return false;
  const Vd f = hn::Div(hn::Sub(time, hn::Set(d, g.t0)), hn::Set(d, g.dt));
  // clampedIndex: clamped, then truncated.
  const Vd top = hn::Set(d, static_cast<double>(g.nodes - 2));
  Vd clamped = hn::IfThenElse(hn::Lt(f, top), f, top);
  const Vd zero = hn::Zero(d);
  clamped = hn::IfThenElse(hn::Gt(clamped, zero), clamped, zero);
  const Vd index = hn::Trunc(clamped);
  const Vd lowest = hn::Set(d, 3.0);
  const Vd highest = hn::Set(d, static_cast<double>(g.nodes - 5));
  const auto interior = hn::And(hn::Ge(index, lowest), hn::Le(index, highest));
  if (g.orderLimit >= 8 && hn::AllTrue(d, interior)) {
    // lagrangeWeights<8>: nodes -3 ... 4.
    const Vd tau = hn::Sub(f, index);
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
      s.weight[j] = hn::Mul(hn::Mul(before[j], after[j]), hn::Set(d, reciprocal[j]));
    }
    s.window = hn::Sub(index, lowest);
    s.everySlotUsed = true;
    return true;
  }
  const std::size_t lanes = hn::Lanes(d);
  HWY_ALIGN double window[kMaxLanes];
  HWY_ALIGN double weight[8][kMaxLanes];
  HWY_ALIGN double used[8][kMaxLanes];
  for (std::size_t k = 0; k < lanes; ++k) {
    const Stencil one = stencilAt(g, laneTimes[k]);
    const int first = std::clamp(one.first, 0, g.nodes - 8);
    const int offset = one.first - first;
    window[k] = first;
    for (int slot = 0; slot < 8; ++slot) {
      const int j = slot - offset;
      const bool inStencil = j >= 0 && j < one.order;
      weight[slot][k] = inStencil ? one.weight[j] : 0.0;
      used[slot][k] = inStencil ? 1.0 : 0.0;
    }
  }
  s.window = hn::Load(d, window);
  for (int slot = 0; slot < 8; ++slot) {
    s.weight[slot] = hn::Load(d, weight[slot]);
    s.used[slot] = hn::Ne(hn::Load(d, used[slot]), zero);
  }
  s.everySlotUsed = false;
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

/// The stencil's samples across lanes: at[m] holds, lane by lane, the m-th of the 8 N values
/// (node m / N, component m % N) that start at each lane's first node. Two and four lanes
/// load each lane's samples as contiguous rows and transpose them (a gather loads element by
/// element, and each lane's samples are adjacent in memory); wider vectors gather.
template <int N>
HWY_INLINE void StencilSamples(Dd d, Vd window, const double* values, Vd at[8 * N]) {
  constexpr int kValues = 8 * N;
#if HWY_TARGET != HWY_SCALAR  // one lane: no shuffles
  constexpr std::size_t kLanes = hn::MaxLanes(Dd());
  if constexpr (kLanes == 4 || kLanes == 2) {
    HWY_ALIGN double first[kLanes];
    hn::Store(window, d, first);
    const double* row[kLanes];
    for (std::size_t k = 0; k < kLanes; ++k) {
      row[k] = values + static_cast<std::size_t>(first[k]) * N;
    }
    for (int m = 0; m < kValues; m += static_cast<int>(kLanes)) {
      if constexpr (kLanes == 4) {
        const Vd a = hn::LoadU(d, row[0] + m), b = hn::LoadU(d, row[1] + m);
        const Vd c = hn::LoadU(d, row[2] + m), e = hn::LoadU(d, row[3] + m);
        const Vd ab0 = hn::InterleaveLower(d, a, b), ab1 = hn::InterleaveUpper(d, a, b);
        const Vd ce0 = hn::InterleaveLower(d, c, e), ce1 = hn::InterleaveUpper(d, c, e);
        at[m] = hn::ConcatLowerLower(d, ce0, ab0);
        at[m + 1] = hn::ConcatLowerLower(d, ce1, ab1);
        at[m + 2] = hn::ConcatUpperUpper(d, ce0, ab0);
        at[m + 3] = hn::ConcatUpperUpper(d, ce1, ab1);
      } else {
        const Vd a = hn::LoadU(d, row[0] + m), b = hn::LoadU(d, row[1] + m);
        at[m] = hn::InterleaveLower(d, a, b);
        at[m + 1] = hn::InterleaveUpper(d, a, b);
      }
    }
    return;
  }
#endif
  {
    const Vd first = hn::Mul(window, hn::Set(d, static_cast<double>(N)));
    for (int m = 0; m < kValues; ++m) {
      at[m] = GatherAt(d, values, hn::Add(first, hn::Set(d, static_cast<double>(m))));
    }
  }
}

/// combine<N>: out[c] = sum_j weight_j value_{first + j, c}, in increasing j, over the slots
/// each lane uses. A lane's sum starts from -0, which adds exactly (-0 + x is x, signed zeros
/// and NaNs included), so that it begins with its first used slot's product as the scalar
/// face's does.
template <int N>
HWY_INLINE void Combine8(Dd d, const StencilLanes& s, const double* values, Vd out[N]) {
  Vd at[8 * N];
  StencilSamples<N>(d, s.window, values, at);
  if (s.everySlotUsed) {
    for (int c = 0; c < N; ++c) out[c] = hn::Mul(s.weight[0], at[c]);
    for (int j = 1; j < 8; ++j) {
      for (int c = 0; c < N; ++c) out[c] = hn::Add(out[c], hn::Mul(s.weight[j], at[j * N + c]));
    }
    return;
  }
  for (int c = 0; c < N; ++c) out[c] = hn::Set(d, -0.0);
  for (int j = 0; j < 8; ++j) {
    for (int c = 0; c < N; ++c) {
      out[c] = hn::IfThenElse(s.used[j], hn::Add(out[c], hn::Mul(s.weight[j], at[j * N + c])),
                              out[c]);
    }
  }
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
    StencilLanes sp, sq;
    const bool vectorised =
        hn::AllTrue(d, hn::IsFinite(t)) && StencilLanesAt(d, e.positionGrid, t, times + i, sp) &&
        (e.sharedStencil ? (sq = sp, true) : StencilLanesAt(d, e.quatGrid, t, times + i, sq));
    if (!vectorised) {
      for (std::size_t k = i; k < i + lanes; ++k) scalarAt(k);
      continue;
    }
    Vd c[3], q[4], r[9];
    Combine8<3>(d, sp, e.positions, c);
    Combine8<4>(d, sq, e.quats, q);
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
  const std::size_t lanes = hn::Lanes(d);
  const Vd zd = hn::Set(d, zDirection);
  const Vd lz = hn::Set(d, -focalLengthMm);
  const Vd one = hn::Set(d, 1.0);
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const auto load = [&](const double* from) {
      return LoadCount(d, from + i, count);
    };
    const Vd lx = hn::Mul(hn::Neg(load(ux)), zd);
    const Vd ly = hn::Mul(hn::Neg(load(uy)), zd);
    const Vd inv = hn::Div(
        one, hn::Sqrt(hn::Add(hn::Add(hn::Mul(lx, lx), hn::Mul(ly, ly)), hn::Mul(lz, lz))));
    const Vd look[3] = {hn::Mul(lx, inv), hn::Mul(ly, inv), hn::Mul(lz, inv)};
    double* const dir[3] = {dirX, dirY, dirZ};
    for (int row = 0; row < 3; ++row) {
      const Vd v = hn::Add(hn::Add(hn::Mul(load(r[3 * row]), look[0]),
                                   hn::Mul(load(r[3 * row + 1]), look[1])),
                           hn::Mul(load(r[3 * row + 2]), look[2]));
      StoreCount(d, v, dir[row] + i, count);
    }
  }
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
