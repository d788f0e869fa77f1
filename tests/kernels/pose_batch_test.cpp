// The pose kernels (pose_batch.h) under every SIMD target: the scalar face's bits
// (pose_interpolation.h, and bodyLook for the poses with their looks) for times inside the grid, near its ends (lower orders), outside it
// and NaN, with a shared stencil and with separate grids for positions and attitudes, from the
// Lagrange weights and from the grids' power forms.
#include <gtest/gtest.h>
#include <swath/pose_batch.h>
#include <swath/power_form_table.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath {
namespace {

using test::sameBits;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Node values of a smooth curve: an orbit-like circle for positions, a slowly turning,
/// not normalised quaternion for attitudes. `flat`: the positions' third component is zero
/// (an equatorial orbit), -0 at the two first and two last nodes and 0 between, so that the
/// sums of the lowest orders at either end are -0, which the batch must keep.
std::vector<double> nodeValues(const LagrangeGrid& g, int components, bool flat = false) {
  std::vector<double> v;
  for (int k = 0; k < g.nodes; ++k) {
    const double t = g.t0 + k * g.dt;
    if (components == 3) {
      const double z = flat ? (k < 2 || k >= g.nodes - 2 ? -0.0 : 0.0) : 2e4 * t;
      v.insert(v.end(), {3.4e6 * std::cos(1e-3 * t), 3.4e6 * std::sin(1e-3 * t), z});
    } else {
      v.insert(v.end(), {0.3 + 1e-3 * t, -0.2 + 2e-4 * t * t, 0.5 - 3e-3 * t,
                         1.1 * std::cos(2e-3 * t)});
    }
  }
  return v;
}

void expectScalarBits(const PoseEphemeris& e, const std::vector<double>& times) {
  const std::size_t n = times.size();
  std::vector<std::vector<double>> c(3, std::vector<double>(n, 7.0));
  std::vector<std::vector<double>> r(9, std::vector<double>(n, 7.0));
  std::vector<std::vector<double>> q(4, std::vector<double>(n, 7.0));
  const PosesOut withoutQuats{{c[0].data(), c[1].data(), c[2].data()},
                              {r[0].data(), r[1].data(), r[2].data(), r[3].data(), r[4].data(),
                               r[5].data(), r[6].data(), r[7].data(), r[8].data()}};
  interpolatePosesBatch(e, times, withoutQuats);
  // Not asked for, the quaternions are not written.
  for (const auto& component : q) {
    for (double v : component) ASSERT_EQ(v, 7.0);
  }
  auto expectBits = [&](bool quats) {
    for (std::size_t k = 0; k < n; ++k) {
      double ec[3], eq[4], er[9];
      interpolatePose(e, times[k], ec, eq, er);
      for (int i = 0; i < 3; ++i) ASSERT_TRUE(sameBits(ec[i], c[i][k])) << "point " << k;
      for (int j = 0; j < 9; ++j) ASSERT_TRUE(sameBits(er[j], r[j][k])) << "point " << k;
      if (!quats) continue;
      for (int j = 0; j < 4; ++j) ASSERT_TRUE(sameBits(eq[j], q[j][k])) << "point " << k;
    }
  };
  expectBits(false);
  PosesOut withQuats = withoutQuats;
  for (int j = 0; j < 4; ++j) withQuats.q[j] = q[j].data();
  interpolatePosesBatch(e, times, withQuats);
  expectBits(true);
  // The poses with the looks through them in one pass: the scalar pose's position and
  // bodyLook through its matrix (a NaN focal-plane point among them).
  auto ux = test::uniform(n, -30.0, 30.0, n + 5);
  const auto uy = test::uniform(n, -0.5, 0.5, n + 6);
  if (n > 6) ux[6] = kNaN;
  std::vector<std::vector<double>> dir(3, std::vector<double>(n, 7.0));
  for (auto& component : c) std::fill(component.begin(), component.end(), 7.0);
  // Not a constant: g++ folds -ux * -1.0 to ux, which turns a NaN's sign.
  volatile double zDirection = -1.0;
  const double zd = zDirection;
  interpolatePoseLooksBatch(e, times, zd, 352.9, ux, uy,
                            PoseLooksOut{{c[0].data(), c[1].data(), c[2].data()},
                                         {dir[0].data(), dir[1].data(), dir[2].data()}});
  for (std::size_t k = 0; k < n; ++k) {
    double ec[3], eq[4], er[9], ed[3];
    interpolatePose(e, times[k], ec, eq, er);
    bodyLook(zd, 352.9, ux[k], uy[k], er, ed);
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(sameBits(ec[i], c[i][k])) << "point " << k;
      ASSERT_TRUE(sameBits(ed[i], dir[i][k])) << "point " << k;
    }
  }
}

TEST(PoseBatch, InterpolatePosesGivesTheScalarBitsUnderEveryTarget) {
  struct Case {
    const char* name;
    LagrangeGrid positions;
    LagrangeGrid quats;
    bool shared;
    bool flat = false;
  };
  const Case cases[] = {
      {"shared stencil", {40, -12.0, 0.7, 8}, {40, -12.0, 0.7, 8}, true},
      {"separate grids", {40, -12.0, 0.7, 8}, {25, -11.0, 1.1, 8}, false},
      {"order capped at 4", {40, -12.0, 0.7, 4}, {40, -12.0, 0.7, 4}, true},
      {"few nodes", {6, -2.0, 0.9, 8}, {3, -1.0, 2.0, 8}, false},
      // Windows of eight that every lower-order stencil shares with its neighbours (CTX's
      // positions have 13 nodes).
      {"eight and thirteen nodes", {8, -2.0, 0.9, 8}, {13, -2.5, 0.6, 8}, false},
      {"thirteen nodes, order capped at 6", {13, -2.0, 0.9, 6}, {13, -2.0, 0.9, 6}, true},
      // CTX's grids: a short one for positions (its unused slots weighted +0), a long one for
      // attitudes; and the same with a zero component (masked instead).
      {"thirteen and forty nodes", {13, -2.0, 0.9, 8}, {40, -2.5, 0.3, 8}, false},
      {"thirteen and forty nodes, a zero component", {13, -2.0, 0.9, 8}, {40, -2.5, 0.3, 8},
       false, true},
  };
  test::forEachSimdTarget([&](const std::string&) {
    for (const Case& k : cases) {
      for (bool byForms : {false, true}) {
        SCOPED_TRACE(std::string(k.name) + (byForms ? ", power forms" : ", Lagrange weights"));
        const std::vector<double> positions = nodeValues(k.positions, 3, k.flat);
        const std::vector<double> quats = nodeValues(k.quats, 4);
        PoseEphemeris e{k.positions, positions.data(), k.quats, quats.data(), k.shared};
        const PowerFormTable positionForms(k.positions.nodes, positions.data(), 3,
                                           k.positions.orderLimit, 0, k.positions.nodes - 1);
        const PowerFormTable quatForms(k.quats.nodes, quats.data(), 4, k.quats.orderLimit, 0,
                                       k.quats.nodes - 1);
        if (byForms) {
          ASSERT_TRUE(positionForms.wholeAndUsable() && quatForms.wholeAndUsable());
          e.positionForms = positionForms.data();
          e.quatForms = quatForms.data();
        }
        const double span = k.positions.dt * k.positions.nodes;
        for (std::size_t n : {0, 1, 3, 4, 5, 8, 9, 17, 1500}) {
          SCOPED_TRACE(n);
          // Mostly inside the grid, some beyond either end, a NaN every few points.
          auto times = test::uniform(n, k.positions.t0 - 0.1 * span, k.positions.t0 + 1.1 * span,
                                     n + 3);
          for (std::size_t i = 5; i < n; i += 37) times[i] = kNaN;
          expectScalarBits(e, times);
          // Whole vectors inside the interior, the vector path everywhere.
          auto inside = test::uniform(n, k.positions.t0 + 4 * k.positions.dt,
                                      k.positions.t0 + (k.positions.nodes - 5) * k.positions.dt,
                                      n + 4);
          expectScalarBits(e, inside);
          // Runs of one time (the pixels of one image line), inside, near the ends, beyond
          // them, NaN, and 0 beside -0: each run's pose is its first point's.
          std::vector<double> runs;
          const double runTimes[] = {inside.empty() ? 0.0 : inside[0], k.positions.t0,
                                     k.positions.t0 - 0.05 * span, kNaN, 0.0, -0.0, 0.0,
                                     k.positions.t0 + 0.5 * span};
          for (std::size_t r = 0; r < n && runs.size() < n; ++r) {
            runs.insert(runs.end(), std::min<std::size_t>(1 + r * 3 % 11, n - runs.size()),
                        runTimes[r % std::size(runTimes)]);
          }
          expectScalarBits(e, runs);
        }
        // Both grids' nodes and their ends exactly, and a hair beyond them.
        std::vector<double> edges;
        for (const LagrangeGrid* g : {&k.positions, &k.quats}) {
          const double last = g->t0 + (g->nodes - 1) * g->dt;
          for (int node = 0; node < g->nodes; ++node) edges.push_back(g->t0 + node * g->dt);
          edges.insert(edges.end(), {std::nextafter(g->t0, -1e9), std::nextafter(last, 1e9)});
        }
        expectScalarBits(e, edges);
      }
    }
  });
}

// Inside its grids, the pose from the power forms is the Lagrange weights' pose to rounding:
// the same polynomial in another basis (positions within 1e-15 of their magnitude here, the
// matrices within 1e-15).
TEST(PoseBatch, PowerFormsGiveTheLagrangeWeightsPoseToRounding) {
  for (const bool shared : {true, false}) {
    const LagrangeGrid positionGrid{13, -2.0, 0.9, 8};
    const LagrangeGrid quatGrid = shared ? positionGrid : LagrangeGrid{40, -2.5, 0.3, 8};
    const std::vector<double> positions = nodeValues(positionGrid, 3);
    const std::vector<double> quats = nodeValues(quatGrid, 4);
    const PoseEphemeris weights{positionGrid, positions.data(), quatGrid, quats.data(), shared};
    const PowerFormTable positionForms(13, positions.data(), 3, 8, 0, 12);
    const PowerFormTable quatForms(quatGrid.nodes, quats.data(), 4, 8, 0, quatGrid.nodes - 1);
    PoseEphemeris forms = weights;
    forms.positionForms = positionForms.data();
    forms.quatForms = quatForms.data();
    const double last = positionGrid.t0 + 12 * positionGrid.dt;
    double worstPosition = 0.0, worstMatrix = 0.0;
    for (double t : test::uniform(5000, positionGrid.t0, last, 21)) {
      double c[3], q[4], r[9], fc[3], fq[4], fr[9];
      interpolatePose(weights, t, c, q, r);
      interpolatePose(forms, t, fc, fq, fr);
      for (int i = 0; i < 3; ++i) worstPosition = std::max(worstPosition, std::abs(c[i] - fc[i]));
      for (int j = 0; j < 9; ++j) worstMatrix = std::max(worstMatrix, std::abs(r[j] - fr[j]));
    }
    EXPECT_LE(worstPosition, 1e-15 * 3.4e6) << shared;
    EXPECT_GT(worstPosition, 0.0) << "the forms were not used";
    EXPECT_LE(worstMatrix, 1e-15) << shared;
    // Beyond the grid (extrapolating) both take the weights: the same bits.
    for (double t : {positionGrid.t0 - 0.5, last + 0.5}) {
      double c[3], q[4], r[9], fc[3], fq[4], fr[9];
      interpolatePose(weights, t, c, q, r);
      interpolatePose(forms, t, fc, fq, fr);
      for (int i = 0; i < 3; ++i) EXPECT_TRUE(sameBits(c[i], fc[i])) << t;
    }
  }
}

TEST(PoseBatch, BodyLooksGiveTheScalarBitsUnderEveryTarget) {
  test::forEachSimdTarget([&](const std::string&) {
    for (std::size_t n : {0, 1, 3, 5, 8, 9, 17, 1500}) {
      SCOPED_TRACE(n);
      auto ux = test::uniform(n, -30.0, 30.0, n + 1);
      const auto uy = test::uniform(n, -0.5, 0.5, n + 2);
      if (n > 3) ux[3] = kNaN;
      std::vector<std::vector<double>> r(9);
      for (int j = 0; j < 9; ++j) r[j] = test::uniform(n, -1.0, 1.0, n + 10 + j);
      const double* const rows[9] = {r[0].data(), r[1].data(), r[2].data(),
                                     r[3].data(), r[4].data(), r[5].data(),
                                     r[6].data(), r[7].data(), r[8].data()};
      for (double zd : {1.0, -1.0}) {
        std::vector<double> dx(n, 7.0), dy(n, 7.0), dz(n, 7.0);
        bodyLooksBatch(zd, 352.9, ux, uy, rows, dx.data(), dy.data(), dz.data());
        for (std::size_t k = 0; k < n; ++k) {
          double m[9], dir[3];
          for (int j = 0; j < 9; ++j) m[j] = r[j][k];
          bodyLook(zd, 352.9, ux[k], uy[k], m, dir);
          ASSERT_TRUE(sameBits(dir[0], dx[k])) << "point " << k;
          ASSERT_TRUE(sameBits(dir[1], dy[k])) << "point " << k;
          ASSERT_TRUE(sameBits(dir[2], dz[k])) << "point " << k;
        }
      }
    }
  });
}

}  // namespace
}  // namespace swath
