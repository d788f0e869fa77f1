// swath's distortion against the reference's outputs in ../shared/reference/distortion.json,
// set by set. Closed-form directions must agree to 1e-9 mm; iterative ones, wherever the
// reference really inverted the point (its output maps back onto the input through the closed
// form), must be `ok` in swath and agree to within the reference's own tolerance. Where
// QUIRKS.md records that the reference is wrong, swath's own behaviour is tested instead.
#include "reference.h"

#include <swath/distortion.h>
#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>
#include <swath/error.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace swath {
namespace {

using test::num;
using test::nums;

DistortionType typeNamed(const std::string& name) {
  const auto& e = test::reference("distortion.json")["meta"]["enum"];
  return static_cast<DistortionType>(e.at(name).get<int>());
}

bool closedFormRemove(DistortionType t) {
  bool out = false;
  forEachDistortionModel([&](auto tag) {
    using M = typename decltype(tag)::type;
    if (M::kType == t) out = M::kClosedForm == distortion::ClosedForm::remove;
  });
  return out;
}

bool isUndefined(const nlohmann::json& set) {
  return set.contains("tags") && set["tags"].dump().find("undefined") != std::string::npos;
}

struct Counts {
  int compared = 0;
  int notInverted = 0;
  int singular = 0;
  double worst = 0.0;
};

// One direction of one set and variant. `closed` tells whether swath computes it in closed
// form; otherwise `back` (the closed form of the other direction) decides which points the
// reference inverted.
Counts checkDirection(const nlohmann::json& set, const nlohmann::json& variant, bool remove,
                      bool closed, const std::string& label) {
  const DistortionType type = typeNamed(set["type"]);
  const std::vector<double> coeffs = nums(set["coeffs"]);
  const double f = num(set["focalLength"]);
  const DistortionModel model(type, coeffs, f);
  const double tol = remove ? num(variant["remove_tolerance"]) : num(variant["apply_tolerance"]);
  SolveOptions options;
  options.precision = remove ? tol : num(variant["apply_desiredPrecision"]);
  options.tolerance = tol;
  const auto& out = variant[remove ? "remove" : "apply"];
  Counts c;
  for (std::size_t i = 0; i < set["points"].size(); ++i) {
    const double x = num(set["points"][i][0]);
    const double y = num(set["points"][i][1]);
    const double rx = num(out[i][0]);
    const double ry = num(out[i][1]);
    const DistortionPoint p = remove ? removeDistortionPoint(model, x, y, options)
                                     : applyDistortionPoint(model, x, y, options);
    if (closed) {
      EXPECT_TRUE(test::closeRel(rx, p.x, 1e-9)) << label << " point " << i;
      EXPECT_TRUE(test::closeRel(ry, p.y, 1e-9)) << label << " point " << i;
      c.worst = std::max({c.worst, std::abs(rx - p.x) / std::max(1.0, std::abs(rx)),
                          std::abs(ry - p.y) / std::max(1.0, std::abs(ry))});
      ++c.compared;
      continue;
    }
    // Did the reference invert this point? Map its output back with swath's closed form (the
    // same formula as the reference's, QUIRKS aside) and see whether it lands on the input.
    const DistortionPoint back = remove ? applyDistortionPoint(model, rx, ry, options)
                                        : removeDistortionPoint(model, rx, ry, options);
    const double scale = 1.0 + std::max(std::abs(x), std::abs(y));
    const double refResidual = std::max(std::abs(back.x - x), std::abs(back.y - y));
    if (!(back.status == PointStatus::ok && refResidual <= 10.0 * std::max(tol, 1e-13) * scale)) {
      ++c.notInverted;
      continue;
    }
    ++c.compared;
    if (p.status == PointStatus::singular) {
      // D8 (simpleFramerISD: dy = ux, singular everywhere): the reference's "result" is its
      // guess, the input, which happens to map onto itself where x = y. swath returns the same
      // latest iterate and says `singular`.
      ++c.singular;
      EXPECT_EQ(p.x, rx) << label << " point " << i;
      EXPECT_EQ(p.y, ry) << label << " point " << i;
      continue;
    }
    EXPECT_EQ(p.status, PointStatus::ok) << label << " point " << i << " (" << x << ", " << y
                                         << "): the reference inverts it";
    // The reference stopped within its tolerance of the root (its residual refResidual);
    // swath converges further, so the two differ by about the reference's own error.
    const double allowed = 2.0 * std::max(tol, refResidual) + 1e-13 * scale;
    EXPECT_NEAR(p.x, rx, allowed) << label << " point " << i;
    EXPECT_NEAR(p.y, ry, allowed) << label << " point " << i;
    c.worst = std::max({c.worst, std::abs(p.x - rx), std::abs(p.y - ry)});
  }
  return c;
}

TEST(DistortionReference, EverySetAgreesWhereTheReferenceIsRight) {
  SWATH_REQUIRE_SHARED();
  const auto& ref = test::reference("distortion.json");
  int sets = 0;
  for (const auto& set : ref["sets"]) {
    const std::string name = set["type"].get<std::string>() + " " +
                             set["source"].get<std::string>().substr(0, 24);
    const DistortionType type = typeNamed(set["type"]);
    if (isUndefined(set)) continue;        // galileossi: the reference read out of bounds (D3)
    if (type == LUNARORBITER) continue;    // the reference is the identity (D1): see below
    ++sets;
    for (const char* variantName : {"default", "tight"}) {
      const auto& variant = set["variants"][variantName];
      const bool removeClosed = closedFormRemove(type);
      const std::string label = name + " " + variantName;
      const Counts r = checkDirection(set, variant, true, removeClosed, label + " remove");
      // CAHVOR apply of the reference is not the inverse of its remove when the offsets are
      // non-zero (D4): only the all-zero MSL set is compared.
      const bool cahvorShifted =
          type == CAHVOR && (num(set["coeffs"][3]) != 0.0 || num(set["coeffs"][4]) != 0.0);
      Counts a;
      if (!cahvorShifted) a = checkDirection(set, variant, false, !removeClosed, label + " apply");
      std::cout << label << ": remove compared " << r.compared << " (worst " << r.worst
                << ", not inverted by the reference " << r.notInverted << ", singular " << r.singular
                << "), apply compared "
                << a.compared << " (worst " << a.worst << ", not inverted " << a.notInverted
                << ")\n";
      EXPECT_GE(r.compared + a.compared, 247) << label;
    }
  }
  EXPECT_EQ(sets, 13);
}

// D4: swath's CAHVOR apply is the inverse of the reference's remove, which swath matches; the
// reference's own apply is not (its round trip misses by up to 0.018 mm inside the detector).
TEST(DistortionReference, CahvorApplyInvertsTheReferenceRemove) {
  SWATH_REQUIRE_SHARED();
  for (const auto& set : test::reference("distortion.json")["sets"]) {
    if (set["type"] != "CAHVOR" || num(set["coeffs"][3]) == 0.0) continue;
    const DistortionModel model(CAHVOR, nums(set["coeffs"]), num(set["focalLength"]));
    const auto& variant = set["variants"]["tight"];
    double referenceMiss = 0.0;
    for (std::size_t i = 0; i <= 220; ++i) {
      const double x = num(set["points"][i][0]), y = num(set["points"][i][1]);
      const DistortionPoint d = applyDistortionPoint(model, x, y);
      ASSERT_EQ(d.status, PointStatus::ok);
      const DistortionPoint u = removeDistortionPoint(model, d.x, d.y);
      EXPECT_NEAR(u.x, x, 1e-10);
      EXPECT_NEAR(u.y, y, 1e-10);
      referenceMiss = std::max(referenceMiss, std::abs(num(variant["roundtrip"][i][0]) - x));
    }
    EXPECT_GT(referenceMiss, 1e-3) << "the reference's CAHVOR apply was expected to be wrong";
  }
}

// D1: the reference leaves LUNARORBITER as the identity; swath implements ISIS's model. With
// the reference set's four coefficients there is no radial term: u = d (1 + px dx + py dy).
TEST(DistortionReference, LunarOrbiterIsTheIsisModelNotTheIdentity) {
  SWATH_REQUIRE_SHARED();
  for (const auto& set : test::reference("distortion.json")["sets"]) {
    if (set["type"] != "LUNARORBITER") continue;
    const std::vector<double> c = nums(set["coeffs"]);
    ASSERT_EQ(c.size(), 4u);
    const DistortionModel model(LUNARORBITER, c, num(set["focalLength"]));
    for (std::size_t i = 0; i <= 220; ++i) {
      const double x = num(set["points"][i][0]), y = num(set["points"][i][1]);
      const DistortionPoint u = removeDistortionPoint(model, x, y);
      const double f = 1.0 + c[0] * x + c[1] * y;
      EXPECT_NEAR(u.x, x * f, 1e-12 * (1 + std::abs(x)));
      EXPECT_NEAR(u.y, y * f, 1e-12 * (1 + std::abs(y)));
      const DistortionPoint d = applyDistortionPoint(model, u.x, u.y);
      ASSERT_EQ(d.status, PointStatus::ok);
      EXPECT_NEAR(d.x, x, 1e-10);
      EXPECT_NEAR(d.y, y, 1e-10);
    }
  }
}

// The reference's error cases: the same kind and message where it raises; where it returns a
// value, swath's value or status as QUIRKS records.
TEST(DistortionReference, EdgeAndErrorCases) {
  SWATH_REQUIRE_SHARED();
  for (const auto& c : test::reference("distortion.json")["edge_and_error_cases"]) {
    const DistortionType type = typeNamed(c["type"]);
    const std::vector<double> coeffs = nums(c["coeffs"]);
    const double x = num(c["x"]), y = num(c["y"]), f = num(c["focalLength"]);
    for (const bool remove : {true, false}) {
      const auto& expected = c[remove ? "remove" : "apply"];
      const std::string label = c["type"].get<std::string>() + (remove ? " remove" : " apply");
      double ox = 0.0, oy = 0.0;
      auto call = [&] {
        if (remove) {
          removeDistortion(x, y, ox, oy, coeffs, f, type);
        } else {
          applyDistortion(x, y, ox, oy, coeffs, f, type);
        }
      };
      if (expected.contains("error")) {
        try {
          call();
          ADD_FAILURE() << label << ": no error";
        } catch (const Error& e) {
          EXPECT_EQ(e.getMessage(), expected["error"]["message"].get<std::string>()) << label;
          EXPECT_EQ(static_cast<int>(e.getError()), expected["error"]["csm_error_type"].get<int>());
          EXPECT_EQ(e.getFunction(), expected["error"]["function"].get<std::string>()) << label;
        }
        continue;
      }
      if (type == LUNARORBITER) {
        // D1: no coefficients is not a Lunar Orbiter model; swath says so.
        EXPECT_THROW(call(), Error) << label;
        continue;
      }
      call();
      const double vx = num(expected["value"][0]), vy = num(expected["value"][1]);
      const DistortionModel model(type, coeffs, f);
      if (type == DAWNFC && remove) {
        // D5: the reference printed "Didn't converge" and returned its input. swath: the
        // solution where one exists (k = 0.001), NaN where none does (k = -0.5, beyond g's
        // maximum).
        if (coeffs[0] > 0) {
          double bx, by;
          applyDistortion(ox, oy, bx, by, coeffs, f, type);
          EXPECT_NEAR(bx, x, 1e-10);
          EXPECT_NEAR(by, y, 1e-10);
        } else {
          EXPECT_TRUE(std::isnan(ox) && std::isnan(oy)) << ox << ", " << oy;
          EXPECT_EQ(removeDistortionPoint(model, x, y).status, PointStatus::outOfDomain);
        }
      } else if (type == LROLROCNAC && !remove) {
        // D6: the reference returned its input; the quadratic has the root (sqrt 5 - 1) / 2.
        EXPECT_EQ(ox, vx);
        EXPECT_NEAR(oy, (std::sqrt(5.0) - 1.0) / 2.0, 1e-15);
      } else {
        EXPECT_NEAR(ox, vx, 1e-12) << label;
        EXPECT_NEAR(oy, vy, 1e-12) << label;
      }
    }
  }
}

}  // namespace
}  // namespace swath
