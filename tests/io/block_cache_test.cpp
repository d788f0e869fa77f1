// GDAL's block cache as swath sets it (swath/block_cache.h): what is set is what GDAL holds.

#include <swath/block_cache.h>

#include <gdal.h>
#include <gtest/gtest.h>

namespace swath {
namespace {

TEST(BlockCache, SetsGdalsOwnCache) {
  const std::size_t before = blockCacheMegabytes();
  setBlockCacheMegabytes(37);
  EXPECT_EQ(blockCacheMegabytes(), 37u);
  EXPECT_EQ(GDALGetCacheMax64(), GIntBig{37} * 1024 * 1024);
  setBlockCacheMegabytes(before);
  EXPECT_EQ(blockCacheMegabytes(), before);
}

}  // namespace
}  // namespace swath
