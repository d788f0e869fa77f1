#include <swath/progress.h>

#include <swath/interruption.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace swath {

namespace {

std::atomic<bool> barLineOpen{false};

int CPL_STDCALL silent(double, const char*, void*) { return TRUE; }

/// GDAL's terminal bar: 41 ticks, a number every fourth (0, 10, ... 100), a dot otherwise.
struct TerminalBar {
  std::FILE* out = stderr;
  double delayS = 1.0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  int lastTick = -1;
  bool shown = false;
  bool finished = false;  // " - done." printed: a second report of 1 (a finish() after the
                          // last add(), say) prints nothing more

  static constexpr int kTicks = 40;

  void draw(double fraction, const char* message) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!shown && elapsed < delayS) return;  // quick work stays silent, even at its end
    if (!shown && message != nullptr && *message != '\0') std::fprintf(out, "%s ", message);
    shown = true;
    const int tick = static_cast<int>(std::floor(fraction * kTicks));
    if (tick < lastTick) {
      lastTick = -1;  // a new bar, as GDALTermProgress restarts on a decrease
      finished = false;
    }
    while (lastTick < tick) {
      ++lastTick;
      if (lastTick % 4 == 0) {
        std::fprintf(out, "%d", lastTick / 4 * 10);
      } else {
        std::fputc('.', out);
      }
    }
    if (fraction >= 1.0 && !finished) {
      std::fputs(" - done.\n", out);
      finished = true;
    }
    barLineOpen.store(!finished);
    std::fflush(out);
  }

  static int CPL_STDCALL callback(double fraction, const char* message, void* data) {
    static_cast<TerminalBar*>(data)->draw(fraction, message);
    return TRUE;
  }
};

struct ScaledPart {
  Progress parent;
  double from = 0.0;
  double to = 1.0;

  static int CPL_STDCALL callback(double fraction, const char* message, void* data) {
    const auto* part = static_cast<ScaledPart*>(data);
    return part->parent(part->from + fraction * (part->to - part->from), message) ? TRUE
                                                                                     : FALSE;
  }
};

}  // namespace

bool terminalBarLineOpen() noexcept { return barLineOpen.load(); }

Progress::Progress() : function_(&silent), data_(nullptr) {}

Progress::Progress(GDALProgressFunc function, void* data, std::shared_ptr<void> owner)
    : function_(function), data_(data), owner_(std::move(owner)) {}

Progress Progress::terminal(std::FILE* out, double delayS) {
  auto bar = std::make_shared<TerminalBar>();
  bar->out = out;
  bar->delayS = delayS;
  void* data = bar.get();
  return Progress(&TerminalBar::callback, data, std::move(bar));
}

Progress Progress::fromGdal(GDALProgressFunc function, void* data) {
  if (function == nullptr) return Progress();
  return Progress(function, data, nullptr);
}

bool Progress::operator()(double fraction, const char* message) const {
  const double f = std::isnan(fraction) ? 0.0 : std::clamp(fraction, 0.0, 1.0);
  const bool goOn = function_(f, message != nullptr ? message : "", data_) != FALSE;
  return goOn && interruptionSignal() == 0;
}

int CPL_STDCALL Progress::forGdal(double fraction, const char* message, void* data) {
  return (*static_cast<const Progress*>(data))(fraction, message) ? TRUE : FALSE;
}

Progress Progress::scaled(double from, double to) const {
  auto part = std::make_shared<ScaledPart>(ScaledPart{*this, from, to});
  void* data = part.get();
  return Progress(&ScaledPart::callback, data, std::move(part));
}

ProgressCounter::ProgressCounter(const Progress& progress, std::size_t total,
                                 const char* message)
    : progress_(progress), total_(total), message_(message) {
  if (!progress_(0.0, message_)) cancel();
}

bool ProgressCounter::forward() {
  const std::size_t done = done_.load(std::memory_order_relaxed);
  const double fraction =
      total_ == 0 ? 1.0 : static_cast<double>(std::min(done, total_)) / static_cast<double>(total_);
  if (!progress_(fraction, message_)) cancel();
  return !cancelled();
}

bool ProgressCounter::add(std::size_t units) {
  done_.fetch_add(units, std::memory_order_relaxed);
  if (cancelled()) return false;
  std::unique_lock lock(forwarding_, std::try_to_lock);
  if (!lock.owns_lock()) return !cancelled();
  return forward();
}

bool ProgressCounter::finish() {
  std::lock_guard lock(forwarding_);
  return forward();
}

}  // namespace swath
