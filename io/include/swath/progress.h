#pragma once
/// Progress reporting in GDAL's convention (GDALProgressFunc, cpl_progress.h): a callback
/// called with the fraction done in [0, 1] and a message, returning false (FALSE) to ask the
/// work to stop. A Progress is such a callback with its data; gdalFunction()/gdalData() hand
/// it to GDAL calls that take one (GDALWarp, GDALTranslate, ...), and any GDAL-style callback
/// can be wrapped into one.
///
/// The terminal bar draws GDAL's "0...10...20...30...40...50...60...70...80...90...100 - done."
/// on stderr (GDALTermProgress itself writes to stdout, where the CLI's output goes), and only
/// once the work has taken longer than a delay (1 s by default): quick work prints nothing.
///
/// Interruption. Once the process has received SIGINT, SIGTERM or SIGHUP (swath/interruption.h)
/// every Progress reports a cancellation, whatever its callback says: the work stops through
/// its ordinary cancellation path.
///
/// Threads. A Progress is not thread-safe (the terminal bar has state). Parallel work reports
/// through a ProgressCounter: workers add what they finished, from any thread; one thread at a
/// time forwards the fraction, and every worker sees a cancellation.

#include <cpl_progress.h>

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <mutex>

namespace swath {

class Progress {
 public:
  /// Prints nothing, never cancels.
  Progress();

  static Progress quiet() { return Progress(); }
  /// The bar on `out` (stderr by default), shown once `delayS` seconds have passed.
  static Progress terminal(std::FILE* out = stderr, double delayS = 1.0);
  /// What a command line uses: quiet() under --quiet, terminal() otherwise.
  static Progress commandLine(bool quietFlag) { return quietFlag ? quiet() : terminal(); }
  /// Wraps a GDAL-style callback and its data (which must outlive the Progress).
  static Progress fromGdal(GDALProgressFunc function, void* data);

  /// Reports `fraction` (clamped to [0, 1]). Returns false when the callback asks to cancel.
  bool operator()(double fraction, const char* message = nullptr) const;

  /// The part [from, to] of this progress: fraction f of the part is from + f (to - from) of
  /// this one, as GDALCreateScaledProgress does.
  Progress scaled(double from, double to) const;

  /// For GDAL calls that take a callback: this Progress (which must outlive the call) with
  /// its interruption check.
  GDALProgressFunc gdalFunction() const { return &Progress::forGdal; }
  void* gdalData() const { return const_cast<Progress*>(this); }

 private:
  Progress(GDALProgressFunc function, void* data, std::shared_ptr<void> owner);
  static int CPL_STDCALL forGdal(double fraction, const char* message, void* data);

  GDALProgressFunc function_;
  void* data_;
  std::shared_ptr<void> owner_;  // keeps data_ alive for the callbacks swath makes itself
};

/// True while a terminal bar has drawn part of its line (so that a message printed now should
/// begin on a new line).
bool terminalBarLineOpen() noexcept;

/// A thread-safe count of work done out of `total` units, forwarded to a Progress.
class ProgressCounter {
 public:
  /// `progress` must outlive the counter; it is called with 0 now.
  ProgressCounter(const Progress& progress, std::size_t total, const char* message = nullptr);

  /// Adds `units` done. Forwards the new fraction unless another thread is forwarding at this
  /// moment (that thread's report, or the next one, covers it). Returns false once cancelled.
  bool add(std::size_t units);
  /// True once the callback asked to cancel (or cancel() was called).
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  /// Forwards the final fraction (1 when every unit was added), from the calling thread.
  bool finish();

 private:
  bool forward();

  const Progress& progress_;
  std::size_t total_;
  const char* message_;
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> cancelled_{false};
  std::mutex forwarding_;
};

}  // namespace swath
