#include <swath/ecef_math.h>
#include <swath/utilities.h>

namespace swath {

EcefVector operator*(double scalar, const EcefVector& vec) {
  return {scalar * vec.x, scalar * vec.y, scalar * vec.z};
}

EcefVector operator*(const EcefVector& vec, double scalar) { return scalar * vec; }

EcefVector operator/(const EcefVector& vec, double scalar) {
  // QUIRKS U11: each component divided (the reference multiplies by 1/scalar, which overflows
  // for tiny divisors and turns 0/tiny into NaN). A zero divisor gives IEEE's answer per
  // component: +-infinity, or NaN for a zero component.
  return {vec.x / scalar, vec.y / scalar, vec.z / scalar};
}

EcefVector operator+(const EcefVector& vec1, const EcefVector& vec2) {
  return {vec1.x + vec2.x, vec1.y + vec2.y, vec1.z + vec2.z};
}

EcefVector operator-(const EcefVector& vec1, const EcefVector& vec2) {
  return {vec1.x - vec2.x, vec1.y - vec2.y, vec1.z - vec2.z};
}

double dot(const EcefVector& vec1, const EcefVector& vec2) {
  return vec1.x * vec2.x + vec1.y * vec2.y + vec1.z * vec2.z;
}

EcefVector cross(const EcefVector& vec1, const EcefVector& vec2) {
  return {vec1.y * vec2.z - vec1.z * vec2.y, vec1.z * vec2.x - vec1.x * vec2.z,
          vec1.x * vec2.y - vec1.y * vec2.x};
}

double norm(const EcefVector& vec) { return norm3(vec.x, vec.y, vec.z); }

EcefVector normalized(const EcefVector& vec) {
  EcefVector out = vec;
  normalize3(out.x, out.y, out.z);
  return out;
}

EcefVector projection(const EcefVector& vec1, const EcefVector& vec2) {
  EcefVector out;
  project3(vec1.x, vec1.y, vec1.z, vec2.x, vec2.y, vec2.z, out.x, out.y, out.z);
  return out;
}

EcefVector rejection(const EcefVector& vec1, const EcefVector& vec2) {
  return vec1 - projection(vec1, vec2);
}

}  // namespace swath
