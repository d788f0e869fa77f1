#include <swath/block_cache.h>

#include <gdal.h>

#include <cstdint>

#include "gdal_support.h"

namespace swath {

namespace {
constexpr std::int64_t kMebibyte = 1024 * 1024;
}

void setBlockCacheMegabytes(std::size_t megabytes) {
  detail::ensureGdalRegistered();
  GDALSetCacheMax64(static_cast<GIntBig>(megabytes) * kMebibyte);
}

std::size_t blockCacheMegabytes() {
  detail::ensureGdalRegistered();
  return static_cast<std::size_t>(GDALGetCacheMax64() / kMebibyte);
}

}  // namespace swath
