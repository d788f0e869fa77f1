#pragma once
/// GDAL's raster block cache, which holds every block read or written until it is evicted: the
/// largest part of a pipeline's memory. GDAL's own default is 5 % of the machine's RAM, so a
/// pipeline's peak memory grows with the raster up to that (1.3 GB for a 8192^2 LUT on a 24 GB
/// machine) and with the machine; swath bounds it instead, so that many jobs share a node. The
/// pipelines read and write each block once, so a small cache costs them nothing (the output's
/// blocks are written out as they are evicted).

#include <cstddef>

namespace swath {

/// The cache the swath commands set unless told (--cache MB).
inline constexpr std::size_t kDefaultBlockCacheMegabytes = 256;

/// Sets GDAL's block cache to `megabytes` MiB (GDALSetCacheMax64), for the whole process.
void setBlockCacheMegabytes(std::size_t megabytes);
/// GDAL's block cache, in MiB.
std::size_t blockCacheMegabytes();

}  // namespace swath
