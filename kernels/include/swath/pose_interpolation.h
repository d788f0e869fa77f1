#pragma once
/// A camera's pose at a time from equally spaced ephemeris nodes, as the line scanner reads
/// it (USGSCSM's lagrangeInterp rule on positions and on quaternions, then the quaternion's
/// matrix): the scalar face of pose_batch.h, which computes the same operations on lanes.

#include <swath/power_form_table.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swath {

/// Equally spaced nodes t0 + k dt, k < nodes, and the highest Lagrange order they allow.
struct LagrangeGrid {
  int nodes = 0;  ///< vectors in the values' array
  double t0 = 0.0;
  double dt = 1.0;
  int orderLimit = 8;
};

/// 1 / prod_{i != j} (j - i) for the Lagrange orders 2, 4, 6, 8 (index order / 2 - 1): the
/// reference divides by these integers; multiplying by their reciprocals changes a weight by
/// at most an ulp and saves eight divisions per interpolation.
struct LagrangeReciprocals {
  double value[4][8] = {};
  constexpr LagrangeReciprocals() {
    for (int o = 0; o < 4; ++o) {
      const int order = 2 * (o + 1);
      for (int j = 0; j < order; ++j) {
        double den = 1.0;
        for (int i = 0; i < order; ++i) {
          if (i != j) den *= static_cast<double>(j - i);
        }
        value[o][j] = 1.0 / den;
      }
    }
  }
};
inline constexpr LagrangeReciprocals kLagrangeReciprocals{};

/// Which nodes to combine, and with which weights: the reference's rule (lagrange.h): interval
/// k = clamp(trunc(f), 0, n - 2), order 8, 6, 4 or 2 as the nodes exist, capped by the grid's
/// limit; a one-node grid is constant.
/// clamp(trunc(f), 0, last) for last >= 0, without a libm call (the baseline x86-64 target
/// has no rounding instruction): clamped first, then converted, which truncates; on [0, last]
/// truncation and floor agree. A NaN lands on `last` (its weights stay NaN).
inline int clampedIndex(double f, int last) {
  const double top = static_cast<double>(last);
  double c = f < top ? f : top;
  c = c > 0.0 ? c : 0.0;
  return static_cast<int>(c);
}

struct Stencil {
  int first = 0;
  int order = 1;
  double weight[8] = {1.0};
};

/// The weights of order O at tau, nodes 1 - O/2 ... O/2: products of (tau - m_i) before and
/// after j, times the reciprocal denominators. O a compile-time constant, so the loops unroll.
template <int O>
inline void lagrangeWeights(double tau, double* weight) {
  constexpr int kFirstNode = 1 - O / 2;
  double before[O];
  double after[O];
  before[0] = 1.0;
  for (int j = 1; j < O; ++j) before[j] = before[j - 1] * (tau - (kFirstNode + (j - 1)));
  after[O - 1] = 1.0;
  for (int j = O - 2; j >= 0; --j) after[j] = after[j + 1] * (tau - (kFirstNode + (j + 1)));
  const double* reciprocal = kLagrangeReciprocals.value[O / 2 - 1];
  for (int j = 0; j < O; ++j) weight[j] = before[j] * after[j] * reciprocal[j];
}

inline Stencil stencilAt(const LagrangeGrid& g, double time) {
  Stencil s;
  if (g.nodes < 2) return s;
  const double f = (time - g.t0) / g.dt;
  const int index = clampedIndex(f, g.nodes - 2);
  const double tau = f - index;
  int order = 2;
  if (index >= 3 && index < g.nodes - 4) {
    order = 8;
  } else if (index >= 2 && index < g.nodes - 3) {
    order = 6;
  } else if (index >= 1 && index < g.nodes - 2) {
    order = 4;
  }
  order = std::min(order, g.orderLimit);
  s.order = order;
  s.first = index - order / 2 + 1;
  switch (order) {
    case 8: lagrangeWeights<8>(tau, s.weight); break;
    case 6: lagrangeWeights<6>(tau, s.weight); break;
    case 4: lagrangeWeights<4>(tau, s.weight); break;
    default: lagrangeWeights<2>(tau, s.weight); break;
  }
  return s;
}

template <int O, int N>
inline void combineOrder(const Stencil& s, const double* values, double out[N]) {
  const double* node = values + static_cast<long>(s.first) * N;
  for (int c = 0; c < N; ++c) out[c] = s.weight[0] * node[c];
  for (int j = 1; j < O; ++j) {
    for (int c = 0; c < N; ++c) out[c] += s.weight[j] * node[j * N + c];
  }
}

/// out = sum_j weight_j * node_{first + j}, N components per node, in increasing j.
template <int N>
inline void combine(const Stencil& s, const double* values, double out[N]) {
  switch (s.order) {
    case 8: combineOrder<8, N>(s, values, out); break;
    case 6: combineOrder<6, N>(s, values, out); break;
    case 4: combineOrder<4, N>(s, values, out); break;
    case 2: combineOrder<2, N>(s, values, out); break;
    default: combineOrder<1, N>(s, values, out); break;
  }
}

/// Row-major body-from-sensor matrix of quaternion q = (x, y, z, w), any non-zero length: the
/// homogeneous form (rotation_matrix.h) divided by |q|^2, which is the matrix of q / |q|.
inline void matrixFromQuat(const double q[4], double r[9]) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double inv = 1.0 / (x * x + y * y + z * z + w * w);
  const double xx = x * x, yy = y * y, zz = z * z, ww = w * w;
  r[0] = (xx - yy - zz + ww) * inv;
  r[1] = 2.0 * (x * y - z * w) * inv;
  r[2] = 2.0 * (x * z + y * w) * inv;
  r[3] = 2.0 * (x * y + z * w) * inv;
  r[4] = (-xx + yy - zz + ww) * inv;
  r[5] = 2.0 * (y * z - x * w) * inv;
  r[6] = 2.0 * (x * z - y * w) * inv;
  r[7] = 2.0 * (y * z + x * w) * inv;
  r[8] = (-xx - yy + zz + ww) * inv;
}


/// A pose ephemeris: positions (3 values a node) and quaternions (x, y, z, w) on their grids.
/// `sharedStencil`: the quaternions take the positions' stencil (same nodes, t0 and dt).
/// `positionForms`, `quatForms`: each grid's power forms (power_form_table.h: a whole, usable
/// table's data()), both or neither; a time inside a grid then takes that grid's polynomial in
/// powers of tau instead of the Lagrange weights (the same polynomial, to a few ulps, at about
/// half the operations), one outside it (extrapolating) the weights.
struct PoseEphemeris {
  LagrangeGrid positionGrid;
  const double* positions = nullptr;
  LagrangeGrid quatGrid;
  const double* quats = nullptr;
  bool sharedStencil = false;
  const double* positionForms = nullptr;
  const double* quatForms = nullptr;
};

/// Where `time` lies inside grid g (0 <= f = (time - t0) / dt <= nodes - 1): its interval
/// (clampedIndex) and tau = f - interval, true; else false.
inline bool intervalInside(const LagrangeGrid& g, double time, int& index, double& tau) {
  const double f = (time - g.t0) / g.dt;
  if (!(f >= 0.0 && f <= static_cast<double>(g.nodes - 1))) return false;
  index = clampedIndex(f, g.nodes - 2);
  tau = f - index;
  return true;
}

/// Interval `index`'s power form at tau (four columns) into `out`.
inline void powerFormAt(const double* forms, int index, double tau, double out[4]) {
  evaluatePowerForm(forms + kPowerFormDoubles * static_cast<std::size_t>(index), tau, out);
}

/// The interpolated position c, quaternion q and body-from-sensor matrix r (row-major, from q)
/// at `time`; all quiet NaN (one bit pattern) at a NaN or infinite time, whose weights would
/// carry NaNs whose sign depends on how the compiler folded the reciprocals.
inline void interpolatePose(const PoseEphemeris& e, double time, double c[3], double q[4],
                            double r[9]) {
  if (!std::isfinite(time)) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    std::fill_n(c, 3, kNaN);
    std::fill_n(q, 4, kNaN);
    std::fill_n(r, 9, kNaN);
    return;
  }
  int index = 0;
  double tau = 0.0;
  const bool byForms = e.positionForms != nullptr && e.quatForms != nullptr;
  const bool positionsByForms = byForms && intervalInside(e.positionGrid, time, index, tau);
  Stencil sp;
  if (positionsByForms) {
    double c4[4];
    powerFormAt(e.positionForms, index, tau, c4);
    std::copy_n(c4, 3, c);
  } else {
    sp = stencilAt(e.positionGrid, time);
    combine<3>(sp, e.positions, c);
  }
  if (e.sharedStencil) {
    // One grid: inside for both or for neither.
    if (positionsByForms) {
      powerFormAt(e.quatForms, index, tau, q);
    } else {
      combine<4>(sp, e.quats, q);
    }
  } else if (byForms && intervalInside(e.quatGrid, time, index, tau)) {
    powerFormAt(e.quatForms, index, tau, q);
  } else {
    combine<4>(stencilAt(e.quatGrid, time), e.quats, q);
  }
  matrixFromQuat(q, r);
}

}  // namespace swath
