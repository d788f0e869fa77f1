#include "pipelines/tile_writer.h"

#include <utility>

namespace swath::pipelines {

TileWriter::TileWriter(RasterWriter& writer, std::size_t capacity)
    : writer_(writer), capacity_(capacity < 1 ? 1 : capacity), thread_([this] { run(); }) {}

TileWriter::~TileWriter() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();  // not finished: the run failed and its file is abandoned
  }
  stop();
}

void TileWriter::stop() noexcept {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  notEmpty_.notify_all();
  notFull_.notify_all();
  if (thread_.joinable()) thread_.join();
}

TileWriter::Band TileWriter::take() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (pool_.empty()) return {};
  Band band = std::move(pool_.back());
  pool_.pop_back();
  return band;
}

void TileWriter::push(Band band) {
  std::unique_lock<std::mutex> lock(mutex_);
  notFull_.wait(lock, [&] { return queue_.size() < capacity_ || error_ || closing_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(band));
  lock.unlock();
  notEmpty_.notify_one();
}

void TileWriter::finish() {
  stop();
  if (error_) std::rethrow_exception(error_);
}

void TileWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    notEmpty_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty() || error_) return;  // closing, and everything written (or given up)
    Band band = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    notFull_.notify_one();
    try {
      if (!band.floats.empty()) {
        writer_.write(band.band, band.window, std::span<const float>(band.floats));
      } else {
        writer_.write(band.band, band.window, std::span<const double>(band.doubles));
      }
      const std::pair<int, int> key{band.window.x0, band.window.y0};
      if (++bandsWritten_[key] == writer_.bandCount()) {
        bandsWritten_.erase(key);
        writer_.flushBlocks(band.window);
      }
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      queue_.clear();
      lock.unlock();
      notFull_.notify_all();
      return;
    }
    lock.lock();
    pool_.push_back(std::move(band));
  }
}

}  // namespace swath::pipelines
