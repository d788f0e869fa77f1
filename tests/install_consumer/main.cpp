#include <swath/types.h>
#include <swath/utilities.h>

#include <cmath>
#include <cstdio>

int main() {
  const swath::EcefVector v{3.0, 4.0, 12.0};
  const double n = swath::norm(v);
  std::printf("norm = %.17g\n", n);
  return std::abs(n - 13.0) < 1e-12 ? 0 : 1;
}
