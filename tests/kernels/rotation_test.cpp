#include <gtest/gtest.h>
#include <swath/types.h>

#include <cmath>

namespace swath {
namespace {

TEST(Rotation, QuarterTurnAboutZTakesXToY) {
  const double h = std::sqrt(0.5);
  const Rotation r(h, 0.0, 0.0, h);
  const Vec3d v = r(Vec3d(1.0, 0.0, 0.0));
  EXPECT_NEAR(v.x, 0.0, 1e-15);
  EXPECT_NEAR(v.y, 1.0, 1e-15);
  EXPECT_NEAR(v.z, 0.0, 1e-15);
}

TEST(Rotation, MatrixRoundTripAndComposition) {
  const Rotation a(0.9, 0.1, -0.3, 0.2);
  const Rotation b(a.toRotationMatrix());
  const Vec3d p(1.5, -2.0, 0.25);
  const Vec3d pa = a(p), pb = b(p);
  EXPECT_NEAR(pa.x, pb.x, 1e-14);
  EXPECT_NEAR(pa.y, pb.y, 1e-14);
  EXPECT_NEAR(pa.z, pb.z, 1e-14);

  const Rotation c(0.2, 0.7, 0.1, -0.4);
  const Vec3d composed = (a * c)(p), nested = a(c(p));
  EXPECT_NEAR(composed.x, nested.x, 1e-14);
  EXPECT_NEAR(composed.y, nested.y, 1e-14);
  EXPECT_NEAR(composed.z, nested.z, 1e-14);

  const Vec3d back = a.inverse()(pa);
  EXPECT_NEAR(back.x, p.x, 1e-14);
  EXPECT_NEAR(back.y, p.y, 1e-14);
  EXPECT_NEAR(back.z, p.z, 1e-14);
}

TEST(Rotation, WrongMatrixSizeIsAnError) {
  EXPECT_THROW(Rotation(std::vector<double>(8, 0.0)), Error);
}

TEST(Error, CarriesKindMessageAndFunction) {
  const Error e(Error::INVALID_USE, "bad thing", "f");
  EXPECT_EQ(e.getError(), Error::INVALID_USE);
  EXPECT_EQ(e.getMessage(), "bad thing");
  EXPECT_EQ(e.getFunction(), "f");
  EXPECT_STREQ(e.what(), "bad thing");
}

}  // namespace
}  // namespace swath
