#pragma once
// A writer thread for the pipelines' outputs, fed through a bounded queue. Workers hand over a
// finished tile's bands and go back to computing instead of queueing on a mutex while GDAL
// copies (and compresses) blocks; the one thread that owns the RasterWriter is the only one
// that touches its dataset, so no lock guards GDAL. The queue is bounded (a few tiles a worker)
// so memory stays flat however far the workers run ahead of the disk, and its buffers are
// recycled, so a tile allocates nothing once the pool has filled.
//
// Values do not depend on the order tiles arrive in: each block is written once, whole. Once
// every band of a window has been written, its blocks leave GDAL's cache for the file at once
// (RasterWriter::flushBlocks), on this thread while the workers compute, instead of piling
// up in the cache until commit() writes them on the caller's.

#include <swath/raster.h>

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace swath::pipelines {

class TileWriter {
 public:
  /// One band of one tile: `doubles` or `floats` holds window.pixelCount() values (the other
  /// stays empty); written to the RasterWriter in the band's own type, converted as
  /// RasterWriter::write does.
  struct Band {
    int band = 1;
    RasterWindow window;
    std::vector<double> doubles;
    std::vector<float> floats;
  };

  /// Starts the thread. `capacity` is the most bands queued at once; push() waits beyond it.
  TileWriter(RasterWriter& writer, std::size_t capacity);
  /// Stops the thread; what is still queued is dropped (the caller abandons the file).
  ~TileWriter();
  TileWriter(const TileWriter&) = delete;
  TileWriter& operator=(const TileWriter&) = delete;

  /// A Band with buffers from the pool (their contents are stale; resize before use).
  Band take();
  /// Queues `band`, waiting while the queue is full. Rethrows the writer thread's error (a
  /// full disk, say) once it has one, so that workers stop computing for nothing.
  void push(Band band);
  /// Waits until every queued band is written and stops the thread; rethrows its error.
  void finish();

 private:
  void run();
  void stop() noexcept;

  RasterWriter& writer_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable notEmpty_, notFull_;
  std::deque<Band> queue_;
  std::vector<Band> pool_;
  std::exception_ptr error_;
  /// Bands written so far of each window (x0, y0) not yet flushed; the writer thread's own.
  std::map<std::pair<int, int>, int> bandsWritten_;
  bool closing_ = false;
  std::thread thread_;
};

}  // namespace swath::pipelines
