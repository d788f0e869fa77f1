#pragma once
/// The two orderings oneTBB guarantees a parallel algorithm, told to ThreadSanitizer.
///
/// oneTBB's scheduler lives in libtbb, which Debian builds without ThreadSanitizer, so TSan
/// sees neither the release with which a spawned task is published nor the acquire with which
/// the caller waits for the last one. It then reports every read of the caller's variables in
/// a worker, and every read of a worker's results after the algorithm returns, as a race
/// (with "[failed to restore the stack]" for the other side). The caller marks the fork and
/// the join here: everything before the fork happens before every slice, every slice happens
/// before everything after the join. Slices are given no order among themselves (they only
/// acquire the fork and only release the join), so a race between two slices is still
/// reported. The tokens are at fixed addresses: a worker must find them without reading the
/// caller's memory first (that read would be reported itself); all parallel calls share them,
/// which at worst hides a race between two unrelated parallel calls that overlap in time.
/// Outside a ThreadSanitizer build the calls compile to nothing.

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#endif

namespace swath {

class ForkJoinEdges {
 public:
  static void beforeFork() noexcept { release(&fork_); }
  static void sliceStarts() noexcept { acquire(&fork_); }
  static void sliceEnds() noexcept { release(&join_); }
  static void afterJoin() noexcept { acquire(&join_); }

 private:
#if defined(__SANITIZE_THREAD__)
  static void release(char* token) noexcept { __tsan_release(token); }
  static void acquire(char* token) noexcept { __tsan_acquire(token); }
#else
  static void release(char*) noexcept {}
  static void acquire(char*) noexcept {}
#endif
  inline static char fork_ = 0;
  inline static char join_ = 0;
};

}  // namespace swath
