// The pose of pose_interpolation.h as SIMD lanes across points: each lane's interval
// polynomials in powers of tau where the ephemeris has them (a point's rows as vectors, then
// de-interleaved), else its Lagrange stencil (order 8, and 6, 4, 2 near the grid's ends: the
// same products in the same order) with the nodes' values loaded as rows and transposed; then
// the quaternion's matrix, and the look of a focal-plane point through each lane's matrix. No
// FMA (as every lane file), so every target gives the scalar face's bits. On the stencil's
// path, grids of fewer than eight nodes or that cap the order take the scalar face; on either,
// vectors with a non-finite time (or, with power forms, a time beyond a grid) do.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/pose_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"
#include "simd/quat_matrix-inl.h"
#include "simd/transpose-inl.h"

#include <swath/pose_batch.h>
#include <swath/simd_target.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// Every lane's stencil in a window of eight nodes from `firstNode`: each slot's weight, and,
/// unless everySlotUsed, which slots a lane uses (all ones, or zero): a lane of order O < 8
/// near the grid's start uses the first O, near its end the last O. In memory: each is read as
/// an operand where it is used, rather than spilled and reloaded by the register allocator.
struct Stencil8 {
  Vd firstNode;
  bool everySlotUsed = true;
  HWY_ALIGN double weight[8][kMaxLanes];
  HWY_ALIGN double used[8][kMaxLanes];
};

/// lagrangeWeights<O> on every lane: the same products in the same order.
template <int O>
HWY_INLINE void LagrangeWeightLanes(Dd d, Vd tau, Vd weight[O]) {
  constexpr int kFirstNode = 1 - O / 2;
  Vd before[O];
  Vd after[O];
  before[0] = hn::Set(d, 1.0);
  for (int j = 1; j < O; ++j) {
    before[j] = hn::Mul(before[j - 1],
                        hn::Sub(tau, hn::Set(d, static_cast<double>(kFirstNode + (j - 1)))));
  }
  after[O - 1] = hn::Set(d, 1.0);
  for (int j = O - 2; j >= 0; --j) {
    after[j] = hn::Mul(after[j + 1],
                       hn::Sub(tau, hn::Set(d, static_cast<double>(kFirstNode + (j + 1)))));
  }
  const double* reciprocal = kLagrangeReciprocals.value[O / 2 - 1];
  for (int j = 0; j < O; ++j) {
    weight[j] = hn::Mul(hn::Mul(before[j], after[j]), hn::Set(d, reciprocal[j]));
  }
}

/// stencilAt on every lane, in a window of eight nodes inside the grid. False when the grid
/// has fewer than eight nodes or caps the order below 8 (the engine's grids never do): those
/// take the scalar face.
///
/// `zeroUnused`: a lane's unused slots get the weight +0 instead, and every slot counts as
/// used. Exact where every node value is finite and not zero: a product with weight +0 is then
/// +-0, and +-0 terms before a lane's first non-zero product (which it has: its weights are
/// not all zero) or after it (the sum is then non-zero or +0) leave the sum's bits alone.
HWY_INLINE bool Stencil8At(Dd d, const LagrangeGrid& g, Vd time, Stencil8& s,
                           bool zeroUnused = false) {
  if (g.nodes < 8 || g.orderLimit < 8) return false;
  const Vd f = hn::Div(hn::Sub(time, hn::Set(d, g.t0)), hn::Set(d, g.dt));
  // clampedIndex: clamped, then truncated (the caller keeps non-finite times out).
  const Vd top = hn::Set(d, static_cast<double>(g.nodes - 2));
  Vd clamped = hn::IfThenElse(hn::Lt(f, top), f, top);
  const Vd zero = hn::Zero(d);
  clamped = hn::IfThenElse(hn::Gt(clamped, zero), clamped, zero);
  const Vd index = hn::Trunc(clamped);
  const Vd lowest = hn::Set(d, 3.0);
  const Vd highest = hn::Set(d, static_cast<double>(g.nodes - 5));
  s.firstNode = hn::Sub(hn::Min(hn::Max(index, lowest), highest), lowest);
  const auto interior = hn::And(hn::Ge(index, lowest), hn::Le(index, highest));
  const Vd tau = hn::Sub(f, index);
  Vd w8[8];
  LagrangeWeightLanes<8>(d, tau, w8);
  // Stored before the test: kept in registers across it, they were spilled and copied.
  for (int j = 0; j < 8; ++j) hn::Store(w8[j], d, s.weight[j]);
  s.everySlotUsed = hn::AllTrue(d, interior);
  if (s.everySlotUsed) return true;
  // Orders 6, 4, 2 at the first three intervals (their stencils start at node 0, the window's
  // first) and at the last three (they end at the last node, the window's last).
  Vd w2[2], w4[4], w6[6];
  LagrangeWeightLanes<2>(d, tau, w2);
  LagrangeWeightLanes<4>(d, tau, w4);
  LagrangeWeightLanes<6>(d, tau, w6);
  const auto intervalIs = [&](int k) { return hn::Eq(index, hn::Set(d, k)); };
  const int last = g.nodes - 2;
  const hn::Mask<Dd> atStart[3] = {intervalIs(0), intervalIs(1), intervalIs(2)};
  const hn::Mask<Dd> atEnd[3] = {intervalIs(last), intervalIs(last - 1), intervalIs(last - 2)};
  const Vd* lower[3] = {w2, w4, w6};
#pragma GCC unroll 8
  for (int slot = 0; slot < 8; ++slot) {
    Vd w = hn::Load(d, s.weight[slot]);  // not w8's registers: they stay dead, not spilled
    auto unused = hn::Lt(index, zero);  // none
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
      const int order = 2 * k + 2;
      if (slot < order) {
        w = hn::IfThenElse(atStart[k], lower[k][slot], w);
      } else {
        unused = hn::Or(unused, atStart[k]);
      }
      if (slot >= 8 - order) {
        w = hn::IfThenElse(atEnd[k], lower[k][slot - (8 - order)], w);
      } else {
        unused = hn::Or(unused, atEnd[k]);
      }
    }
    if (zeroUnused) {
      hn::Store(hn::IfThenZeroElse(unused, w), d, s.weight[slot]);
    } else {
      hn::Store(w, d, s.weight[slot]);
      hn::Store(hn::VecFromMask(d, hn::Not(unused)), d, s.used[slot]);
    }
  }
  s.everySlotUsed = zeroUnused;
  return true;
}

/// Whether a grid's nodes are few enough to look at once a call (at most 32) and every value
/// is finite and not zero: Stencil8At's zeroUnused is then exact.
HWY_INLINE bool FewNonZeroNodes(Dd d, const LagrangeGrid& g, const double* values,
                                 int components) {
  if (g.nodes > 32) return false;
  const std::size_t n = static_cast<std::size_t>(g.nodes * components);
  const Vd largest = hn::Set(d, std::numeric_limits<double>::max());
  auto ok = hn::Eq(hn::Zero(d), hn::Zero(d));
  std::size_t k = 0;
  for (; k + hn::Lanes(d) <= n; k += hn::Lanes(d)) {
    const Vd a = hn::Abs(hn::LoadU(d, values + k));
    ok = hn::And(ok, hn::And(hn::Gt(a, hn::Zero(d)), hn::Le(a, largest)));
  }
  bool all = hn::AllTrue(d, ok);
  for (; k < n; ++k) {
    all &= std::abs(values[k]) > 0.0 && std::abs(values[k]) <= std::numeric_limits<double>::max();
  }
  return all;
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
      Transpose4(d, hn::LoadU(d, row_[0] + m), hn::LoadU(d, row_[1] + m),
                 hn::LoadU(d, row_[2] + m), hn::LoadU(d, row_[3] + m), v);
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

/// out[c] += weight_j value_{first + j, c} (or = for j = 0 unless kMasked), in increasing j,
/// over the slots each lane uses when kMasked; each group of values is used as it is loaded,
/// so that few vectors are live (the unrolled loops make every index a constant).
template <int N, bool kMasked>
HWY_INLINE void AccumulateRows(Dd d, const Stencil8& s, const StencilRows<N>& rows,
                               Vd out[N]) {
  constexpr int kGroup = StencilRows<N>::kGroup;
#pragma GCC unroll 32
  for (int m = 0; m < 8 * N; m += kGroup) {
    Vd v[kGroup];
    rows.load(d, m, v);
#pragma GCC unroll 4
    for (int u = 0; u < kGroup; ++u) {
      const int j = (m + u) / N, c = (m + u) % N;
      const Vd term = hn::Mul(hn::Load(d, s.weight[j]), v[u]);
      if constexpr (kMasked) {
        out[c] = hn::IfThenElse(hn::MaskFromVec(hn::Load(d, s.used[j])), hn::Add(out[c], term),
                                out[c]);
      } else {
        out[c] = j == 0 ? term : hn::Add(out[c], term);
      }
    }
  }
}

/// combine<N>: out[c] = sum_j weight_j value_{first + j, c}, in increasing j. Lanes of lower
/// orders sum over the slots each uses from -0, which adds exactly (-0 + x is x, signed zeros
/// included), so that each begins with its first slot's product as combine does.
template <int N>
HWY_INLINE void Combine8(Dd d, const Stencil8& s, const double* values, Vd out[N]) {
  const StencilRows<N> rows(d, s.firstNode, values);
  if (s.everySlotUsed) {
    AccumulateRows<N, false>(d, s, rows, out);
    return;
  }
  for (int c = 0; c < N; ++c) out[c] = hn::Set(d, -0.0);
  AccumulateRows<N, true>(d, s, rows, out);
}

#if HWY_TARGET != HWY_SCALAR
/// Four lanes: each lane's sum with the node's components as the vector's lanes (a quaternion
/// is one row of four, a position three and the next node's first, unused), its weight j
/// broadcast from the stencil: the same products and sums in the same order as combine, with
/// no shuffle per node value (the transposed rows took eight a group of four values); one
/// transpose of the four sums at the end. The rows of lane k start at rows[k].
constexpr bool kSumsByLane = hn::MaxLanes(Dd()) == 4;

/// combine<3> and combine<4> of lane k: sum_j weight_j row_j in increasing j, from -0 over the
/// used slots where masked (as Combine8); one broadcast of each weight where the quaternions
/// share the positions' stencil.
template <bool kMaskedP, bool kMaskedQ, bool kShared>
HWY_INLINE void LaneSums(Dd d, const Stencil8& sp, const Stencil8& sq, std::size_t k,
                         const double* positionRows, const double* quatRows, Vd& c, Vd& q) {
  c = hn::Set(d, -0.0);
  q = c;
  const auto add = [&](bool masked, const Stencil8& s, int j, Vd weight, Vd row, Vd& sum) {
    const Vd term = hn::Mul(weight, row);
    if (masked) {
      sum = hn::IfThenElse(hn::MaskFromVec(hn::Set(d, s.used[j][k])), hn::Add(sum, term), sum);
    } else {
      sum = j == 0 ? term : hn::Add(sum, term);
    }
  };
#pragma GCC unroll 8
  for (int j = 0; j < 8; ++j) {
    const Vd wp = hn::Set(d, sp.weight[j][k]);
    const Vd wq = kShared ? wp : hn::Set(d, sq.weight[j][k]);
    add(kMaskedP, sp, j, wp, hn::LoadU(d, positionRows + 3 * j), c);
    add(kMaskedQ, sq, j, wq, hn::LoadU(d, quatRows + 4 * j), q);
  }
}

/// Combine8 of the positions and the quaternions on four lanes by LaneSums. `tail`: the
/// positions' last eight nodes and a zero, for the windows that end at the last node (a row of
/// four would read past it).
template <bool kMaskedP, bool kMaskedQ, bool kShared>
HWY_INLINE void CombineByLanes(Dd d, const Stencil8& sp, const Stencil8& sq,
                               const PoseEphemeris& e, const double* tail, Vd c[3], Vd q[4]) {
  HWY_ALIGN double firstP[kMaxLanes];
  HWY_ALIGN double firstQ[kMaxLanes];
  hn::Store(sp.firstNode, d, firstP);
  if (!kShared) hn::Store(sq.firstNode, d, firstQ);
  Vd sumC[4], sumQ[4];
#pragma GCC unroll 4
  for (std::size_t k = 0; k < 4; ++k) {
    const std::int64_t nodeP = static_cast<std::int64_t>(firstP[k]);
    const std::int64_t nodeQ = kShared ? nodeP : static_cast<std::int64_t>(firstQ[k]);
    const double* positionRows =
        nodeP == e.positionGrid.nodes - 8 ? tail : e.positions + nodeP * 3;
    LaneSums<kMaskedP, kMaskedQ, kShared>(d, sp, sq, k, positionRows, e.quats + nodeQ * 4,
                                          sumC[k], sumQ[k]);
  }
  Vd v[4];
  Transpose4(d, sumC[0], sumC[1], sumC[2], sumC[3], v);
  for (int i = 0; i < 3; ++i) c[i] = v[i];
  Transpose4(d, sumQ[0], sumQ[1], sumQ[2], sumQ[3], q);
}

/// CombineByLanes with the masks and the sharing known at compile time.
HWY_INLINE void PoseSumsByLanes(Dd d, const Stencil8& sp, const Stencil8& sq,
                                const PoseEphemeris& e, const double* tail, Vd c[3], Vd q[4]) {
  if (e.sharedStencil) {
    if (sp.everySlotUsed) {
      CombineByLanes<false, false, true>(d, sp, sp, e, tail, c, q);
    } else {
      CombineByLanes<true, true, true>(d, sp, sp, e, tail, c, q);
    }
  } else if (sp.everySlotUsed) {
    if (sq.everySlotUsed) {
      CombineByLanes<false, false, false>(d, sp, sq, e, tail, c, q);
    } else {
      CombineByLanes<false, true, false>(d, sp, sq, e, tail, c, q);
    }
  } else if (sq.everySlotUsed) {
    CombineByLanes<true, false, false>(d, sp, sq, e, tail, c, q);
  } else {
    CombineByLanes<true, true, false>(d, sp, sq, e, tail, c, q);
  }
}
#else
constexpr bool kSumsByLane = false;
#endif

// A row of a power form (power_form_table.h): one vector of four on AVX2 and wider, two on
// 128 bits, four on the scalar target.
using D4 = hn::CappedTag<double, 4>;
inline constexpr std::size_t kRowLanes = hn::MaxLanes(D4());
inline constexpr std::size_t kRowParts = 4 / kRowLanes;
static_assert(kRowParts * kRowLanes == 4 && kPowerFormRowStride == 4);

/// evaluatePowerForm's columns [k * kRowLanes, (k + 1) * kRowLanes) of `rows` at tau: its
/// operations in its order.
HWY_INLINE hn::Vec<D4> PowerFormPart(const double* rows, hn::Vec<D4> t, hn::Vec<D4> t2,
                                     hn::Vec<D4> t4) {
  const D4 d4;
  const auto pair = [&](std::size_t m) {
    return hn::Add(hn::LoadU(d4, rows + 4 * m), hn::Mul(hn::LoadU(d4, rows + 4 * m + 4), t));
  };
  const auto low = hn::Add(pair(0), hn::Mul(pair(2), t2));
  const auto high = hn::Add(pair(4), hn::Mul(pair(6), t2));
  return hn::Add(low, hn::Mul(high, t4));
}

/// Each lane's interval of grid g and its tau, for times inside the grid (powerFormAt's).
/// (Sized for this target's vectors: a block of them stays within a few cache lines.)
struct FormStencil {
  static constexpr std::size_t kLanes = hn::MaxLanes(Dd());
  HWY_ALIGN std::int64_t offset[kLanes];  // doubles from the table's start
  HWY_ALIGN double tau[3][kLanes];         // tau, tau^2, tau^4
};

/// powerFormAt's interval and tau on every lane; false unless every lane lies inside g.
HWY_INLINE bool FormStencilAt(Dd d, const LagrangeGrid& g, Vd time, FormStencil& s) {
  const Vd f = hn::Div(hn::Sub(time, hn::Set(d, g.t0)), hn::Set(d, g.dt));
  const auto inside = hn::And(hn::Ge(f, hn::Zero(d)),
                              hn::Le(f, hn::Set(d, static_cast<double>(g.nodes - 1))));
  if (!hn::AllTrue(d, inside)) return false;
  const Vd top = hn::Set(d, static_cast<double>(g.nodes - 2));
  const Vd index = hn::Trunc(hn::IfThenElse(hn::Lt(f, top), f, top));  // clampedIndex
  const Vd tau = hn::Sub(f, index);
  const Vd tau2 = hn::Mul(tau, tau);
  hn::Store(tau, d, s.tau[0]);
  hn::Store(tau2, d, s.tau[1]);
  hn::Store(hn::Mul(tau2, tau2), d, s.tau[2]);
  // The index's bits plus 2^52's, less 2^52's, are the index (a whole number below 2^52 sits
  // in the mantissa's low bits): AVX2 has no conversion of doubles to 64-bit integers.
  const hn::RebindToSigned<Dd> di;
  const Vd twoTo52 = hn::Set(d, 0x1p52);
  const auto whole = hn::Sub(hn::BitCast(di, hn::Add(index, twoTo52)), hn::BitCast(di, twoTo52));
  static_assert(kPowerFormDoubles == 32);
  hn::Store(hn::ShiftLeft<5>(whole), di, s.offset);
  return true;
}

/// Each lane's value of a grid's forms at its stencil, four columns, by points: results in
/// rows of four (one point each) de-interleaved into one vector a column. On four lanes
/// (AVX2: a row is one vector) the rows go by a transpose in registers; elsewhere through
/// memory.
/// (A template, so that the branch for the other widths is discarded.)
template <class D>
HWY_INLINE void FormsAt(D d, const double* forms, const FormStencil& s, hn::Vec<D> out[4]) {
  const D4 d4;
#if HWY_TARGET != HWY_SCALAR
  if constexpr (hn::MaxLanes(D()) == 4 && kRowParts == 1) {
    const auto row = [&](std::size_t p) {
      return PowerFormPart(forms + s.offset[p], hn::Set(d4, s.tau[0][p]),
                           hn::Set(d4, s.tau[1][p]), hn::Set(d4, s.tau[2][p]));
    };
    Transpose4(d, row(0), row(1), row(2), row(3), out);
    return;
  }
#endif
  HWY_ALIGN double result[kMaxLanes][4];
  for (std::size_t p = 0; p < hn::Lanes(d); ++p) {
    const double* rows = forms + s.offset[p];
    const auto t = hn::Set(d4, s.tau[0][p]);
    const auto t2 = hn::Set(d4, s.tau[1][p]);
    const auto t4 = hn::Set(d4, s.tau[2][p]);
    for (std::size_t k = 0; k < kRowParts; ++k) {
      hn::Store(PowerFormPart(rows + k * kRowLanes, t, t2, t4), d4, result[p] + k * kRowLanes);
    }
  }
  hn::LoadInterleaved4(d, &result[0][0], out[0], out[1], out[2], out[3]);
}

/// Vectors whose power-form stencils are found in one pass before their forms are evaluated:
/// each vector's chain (a division, the truncation, tau's powers) is then independent of the
/// forms' loads and sums, which the out-of-order window could not overlap within one vector.
constexpr std::size_t kFormBlock = 8;

/// The power-form stencils of a block of vectors: both grids' (the quaternions' only where
/// they have their own), and whether every lane of a vector lies inside both grids.
struct FormBlock {
  FormStencil position[kFormBlock];
  FormStencil quat[kFormBlock];
  bool inside[kFormBlock];
};

/// The stencils of `vectors` (at most kFormBlock) vectors of times from `times`.
HWY_INLINE void FormBlockAt(Dd d, const PoseEphemeris& e, const double* times,
                            std::size_t vectors, FormBlock& b) {
  for (std::size_t v = 0; v < vectors; ++v) {
    const Vd t = hn::LoadU(d, times + v * hn::Lanes(d));
    b.inside[v] = FormStencilAt(d, e.positionGrid, t, b.position[v]) &&
                  (e.sharedStencil || FormStencilAt(d, e.quatGrid, t, b.quat[v]));
  }
}

/// A vector of poses from the grids' power forms at vector v of block b (inside both grids).
HWY_INLINE void PoseFromForms(Dd d, const PoseEphemeris& e, const FormBlock& b, std::size_t v,
                              Vd c[3], Vd q[4]) {
  Vd c4[4];
  FormsAt(d, e.positionForms, b.position[v], c4);
  for (int k = 0; k < 3; ++k) c[k] = c4[k];
  FormsAt(d, e.quatForms, e.sharedStencil ? b.position[v] : b.quat[v], q);
}

/// interpolatePose of every time, each pose handed to `sink`: sink.vector(i, c, q, r) for the
/// lanes' points i, i + 1, ..., sink.point(k, c, q, r) for one point by the scalar face, and
/// sink.repeat(i) for a vector whose times all have the bits of times[i - 1] (its pose).
template <class Sink>
HWY_INLINE void PoseLoop(const PoseEphemeris& e, const double* HWY_RESTRICT times,
                         std::size_t n, Sink& sink) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  auto scalarAt = [&](std::size_t k) {
    double c[3], q[4], r[9];
    interpolatePose(e, times[k], c, q, r);
    sink.point(k, c, q, r);
  };
  // The positions' last eight nodes and a zero (CombineByLanes).
  HWY_ALIGN double positionTail[8 * 3 + 1] = {};
  if (kSumsByLane && e.positionGrid.nodes >= 8) {
    std::copy_n(e.positions + 3 * (e.positionGrid.nodes - 8), 8 * 3, positionTail);
  }
  // Unused position slots weighted +0 rather than masked where that is exact (the positions
  // of a short grid lie near its ends in most vectors: CTX's have 13 nodes); only where the
  // quaternions have their own stencil, which keeps its masks.
  const bool zeroUnused = !e.sharedStencil && FewNonZeroNodes(d, e.positionGrid, e.positions, 3);
  const bool byForms = e.positionForms != nullptr && e.quatForms != nullptr;
  FormBlock block;
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    const std::size_t v = (i / lanes) % kFormBlock;
    if (byForms && v == 0) {
      FormBlockAt(d, e, times + i, std::min(kFormBlock, (n - i) / lanes), block);
    }
    const Vd t = hn::LoadU(d, times + i);
    // The pixels of one image line share its time (a row of an ortho grid): a group whose
    // times all have the previous point's bits (not merely its value: -0 and 0) takes that
    // point's pose.
    const hn::RebindToUnsigned<Dd> du;
    if (i > 0 && hn::AllTrue(du, hn::Eq(hn::BitCast(du, t),
                                        hn::BitCast(du, hn::Set(d, times[i - 1]))))) {
      sink.repeat(i);
      continue;
    }
    Vd c[3], q[4], r[9];
    if (byForms) {
      // Every lane inside both grids by their forms; a vector with a lane outside either (or
      // a non-finite time), point by point as the scalar face decides.
      if (!block.inside[v]) {
        for (std::size_t k = i; k < i + lanes; ++k) scalarAt(k);
        continue;
      }
      PoseFromForms(d, e, block, v, c, q);
    } else {
      Stencil8 sp, ownQuatStencil;
      const bool vectorised =
          hn::AllTrue(d, hn::IsFinite(t)) && Stencil8At(d, e.positionGrid, t, sp, zeroUnused) &&
          (e.sharedStencil || Stencil8At(d, e.quatGrid, t, ownQuatStencil));
      const Stencil8& sq = e.sharedStencil ? sp : ownQuatStencil;
      if (!vectorised) {
        for (std::size_t k = i; k < i + lanes; ++k) scalarAt(k);
        continue;
      }
#if HWY_TARGET != HWY_SCALAR
      if constexpr (kSumsByLane) {
        PoseSumsByLanes(d, sp, sq, e, positionTail, c, q);
      } else
#endif
      {
        Combine8<3>(d, sp, e.positions, c);
        Combine8<4>(d, sq, e.quats, q);
      }
    }
    MatrixFromQuat(d, q, r);
    sink.vector(i, c, q, r);
  }
  for (; i < n; ++i) scalarAt(i);
}

/// PoseLoop's sink of InterpolatePoses: the arrays of PosesOut.
struct PoseArrays {
  const PosesOut& out;
  bool keepQuats = out.q[0] != nullptr;

  HWY_INLINE void vector(std::size_t i, const Vd c[3], const Vd q[4], const Vd r[9]) {
    const Dd d;
    for (int k = 0; k < 3; ++k) hn::StoreU(c[k], d, out.c[k] + i);
    for (int j = 0; j < 9; ++j) hn::StoreU(r[j], d, out.r[j] + i);
    if (keepQuats) {
      for (int j = 0; j < 4; ++j) hn::StoreU(q[j], d, out.q[j] + i);
    }
  }
  void point(std::size_t k, const double c[3], const double q[4], const double r[9]) {
    for (int i = 0; i < 3; ++i) out.c[i][k] = c[i];
    for (int j = 0; j < 9; ++j) out.r[j][k] = r[j];
    if (keepQuats) {
      for (int j = 0; j < 4; ++j) out.q[j][k] = q[j];
    }
  }
  HWY_INLINE void repeat(std::size_t i) {
    const Dd d;
    for (int k = 0; k < 3; ++k) hn::StoreU(hn::Set(d, out.c[k][i - 1]), d, out.c[k] + i);
    for (int j = 0; j < 9; ++j) hn::StoreU(hn::Set(d, out.r[j][i - 1]), d, out.r[j] + i);
    if (keepQuats) {
      for (int j = 0; j < 4; ++j) hn::StoreU(hn::Set(d, out.q[j][i - 1]), d, out.q[j] + i);
    }
  }
};

void InterpolatePoses(const PoseEphemeris& e, const double* HWY_RESTRICT times,
                      const PosesOut& out, std::size_t n) {
  PoseArrays sink{out};
  PoseLoop(e, times, n, sink);
}

/// bodyLook's unit camera look of the focal-plane points (ux, uy): (-ux zd, -uy zd, -f) times
/// one reciprocal square root.
struct CameraLook {
  Vd zd, lz, one;
  CameraLook(Dd d, double zDirection, double focalLengthMm)
      : zd(hn::Set(d, zDirection)), lz(hn::Set(d, -focalLengthMm)), one(hn::Set(d, 1.0)) {}

  HWY_INLINE void at(Vd ux, Vd uy, Vd look[3]) const {
    const Vd lx = hn::Mul(hn::Neg(ux), zd);
    const Vd ly = hn::Mul(hn::Neg(uy), zd);
    const Vd inv = hn::Div(
        one, hn::Sqrt(hn::Add(hn::Add(hn::Mul(lx, lx), hn::Mul(ly, ly)), hn::Mul(lz, lz))));
    look[0] = hn::Mul(lx, inv);
    look[1] = hn::Mul(ly, inv);
    look[2] = hn::Mul(lz, inv);
  }
};

/// One row (r0, r1, r2) of a matrix times the look, in bodyLook's order.
HWY_INLINE Vd RotatedRow(const Vd r0, const Vd r1, const Vd r2, const Vd look[3]) {
  return hn::Add(hn::Add(hn::Mul(r0, look[0]), hn::Mul(r1, look[1])), hn::Mul(r2, look[2]));
}

/// PoseLoop's sink of InterpolatePoseLooks: each position, and the look through each matrix
/// (not stored). A repeated time's matrix is its scalar pose's, kept for the next repeat.
struct PoseLooks {
  const PoseEphemeris& e;
  const double* times;
  double zDirection, focalLengthMm;
  const double* ux;
  const double* uy;
  const PoseLooksOut& out;
  CameraLook camera;
  std::uint64_t keptTimeBits = 0;
  bool kept = false;
  double keptR[9] = {};

  HWY_INLINE void look(std::size_t i, const Vd r[9]) {
    const Dd d;
    Vd l[3];
    camera.at(hn::LoadU(d, ux + i), hn::LoadU(d, uy + i), l);
    for (int row = 0; row < 3; ++row) {
      hn::StoreU(RotatedRow(r[3 * row], r[3 * row + 1], r[3 * row + 2], l), d, out.dir[row] + i);
    }
  }
  HWY_INLINE void vector(std::size_t i, const Vd c[3], const Vd*, const Vd r[9]) {
    const Dd d;
    for (int k = 0; k < 3; ++k) hn::StoreU(c[k], d, out.c[k] + i);
    look(i, r);
  }
  void point(std::size_t k, const double c[3], const double*, const double r[9]) {
    for (int i = 0; i < 3; ++i) out.c[i][k] = c[i];
    double dir[3];
    bodyLook(zDirection, focalLengthMm, ux[k], uy[k], r, dir);
    for (int i = 0; i < 3; ++i) out.dir[i][k] = dir[i];
  }
  HWY_INLINE void repeat(std::size_t i) {
    const Dd d;
    for (int k = 0; k < 3; ++k) hn::StoreU(hn::Set(d, out.c[k][i - 1]), d, out.c[k] + i);
    const auto bits = std::bit_cast<std::uint64_t>(times[i - 1]);
    if (!kept || bits != keptTimeBits) {
      double c[3], q[4];
      interpolatePose(e, times[i - 1], c, q, keptR);
      keptTimeBits = bits;
      kept = true;
    }
    Vd r[9];
    for (int j = 0; j < 9; ++j) r[j] = hn::Set(d, keptR[j]);
    look(i, r);
  }
};

void InterpolatePoseLooks(const PoseEphemeris& e, const double* HWY_RESTRICT times,
                          double zDirection, double focalLengthMm, const double* HWY_RESTRICT ux,
                          const double* HWY_RESTRICT uy, const PoseLooksOut& out, std::size_t n) {
  const Dd d;
  PoseLooks sink{e, times, zDirection, focalLengthMm, ux, uy, out,
                 CameraLook(d, zDirection, focalLengthMm)};
  PoseLoop(e, times, n, sink);
}

void BodyLooks(double zDirection, double focalLengthMm, const double* HWY_RESTRICT ux,
               const double* HWY_RESTRICT uy, const double* const* r, double* HWY_RESTRICT dirX,
               double* HWY_RESTRICT dirY, double* HWY_RESTRICT dirZ, std::size_t n) {
  const Dd d;
  const CameraLook camera(d, zDirection, focalLengthMm);
  const double* const m[9] = {r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]};
  double* const dir[3] = {dirX, dirY, dirZ};
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const auto load = [&](const double* from) { return LoadCount(d, from + i, count); };
    Vd look[3];
    camera.at(load(ux), load(uy), look);
    for (int row = 0; row < 3; ++row) {
      StoreCount(d,
                 RotatedRow(load(m[3 * row]), load(m[3 * row + 1]), load(m[3 * row + 2]), look),
                 dir[row] + i, count);
    }
  });
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(InterpolatePoses);
HWY_EXPORT(BodyLooks);
HWY_EXPORT(InterpolatePoseLooks);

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

void interpolatePoseLooks(const PoseEphemeris& e, const double* times, double zDirection,
                          double focalLengthMm, const double* ux, const double* uy,
                          const PoseLooksOut& out, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(InterpolatePoseLooks)(e, times, zDirection, focalLengthMm, ux, uy, out, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
