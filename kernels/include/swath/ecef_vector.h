#pragma once
/// swath::EcefVector replaces csm::EcefVector: a body-fixed (ECEF-like) vector in metres.

namespace swath {

struct EcefVector {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

}  // namespace swath
