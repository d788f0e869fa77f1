#include <swath/version.h>

#include <oneapi/tbb/version.h>

namespace swath {

std::string versionString() {
  return std::string("swath 0.1.0 (oneTBB ") + TBB_VERSION_STRING + ")";
}

}  // namespace swath
