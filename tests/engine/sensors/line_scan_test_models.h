#pragma once
// Line-scan models the engine's tests share: a real or USGSCSM ISD by name, and the CTX camera
// with a closed-form-apply distortion (TRANSVERSE near the identity), which the line scanner's
// fast paths treat apart from the remove-closed models.

#include "reference.h"

#include <swath/sensors/line_scan_model.h>
#include <swath/sensors/sensor_model.h>

#include <string>
#include <vector>

namespace swath::test {

inline LineScanModel lineScanModelOf(const std::string& isd) {
  const SensorModel m = SensorModel::fromIsdFile(sharedDir() / "isds" / isd);
  return *m.lineScanModel();
}

inline LineScanModel ctxWithTransverse() {
  LineScanState st = lineScanModelOf("ctx_isd.json").state();
  std::vector<double> c(20, 0.0);
  c[1] = 1.0;          // dx = ux + ...
  c[10 + 2] = 1.0;     // dy = uy + ...
  c[6] = 2.0e-5;       // x^3
  c[8] = 1.0e-5;       // x y^2
  c[10 + 7] = 3.0e-5;  // x^2 y
  c[10 + 3] = 1.0e-4;  // x^2 in dy: bends the detector line
  st.interior.distortion = TRANSVERSE;
  st.interior.distortionCoefficients = c;
  return LineScanModel(st);
}

}  // namespace swath::test
