#pragma once
/// A thread's last few tables built from some arrays of doubles, each given again while later
/// calls pass arrays equal to its own. For the batch faces that tabulate their inputs (an
/// ephemeris' power forms, an image's jitter per line) and are called slice by slice with the
/// same inputs, as the executor's threads call them: without it each slice pays the whole
/// table again.

#include <array>
#include <cstddef>
#include <cstring>
#include <initializer_list>
#include <span>
#include <vector>

namespace swath {

/// Tables above this many doubles (key and table together) are not kept: a thread holds what
/// it keeps (ThreadMemo::kEntries tables) for its lifetime. Such a table serves batches of at
/// least as many points, which pay its build many times over anyway.
inline constexpr std::size_t kThreadMemoDoubles = std::size_t{1} << 20;  // 8 MiB

template <class Table>
class ThreadMemo {
 public:
  /// Tables kept: a caller alternating between a few inputs (positions, velocities and
  /// attitudes of one ephemeris) finds each; the oldest is replaced.
  static constexpr std::size_t kEntries = 4;

  /// The table of `key`: a kept one if its key was equal, bit for bit (compared element by
  /// element, not trusted by address: a caller may change an array in place), else
  /// `build(table)` into a fresh one, kept for later calls. The reference stays valid until
  /// this memo's next call. A table of more than kThreadMemoDoubles with its key
  /// (`tableDoubles`: its size) is built into `unkept`, the caller's, and not kept.
  template <class Build>
  const Table& get(std::initializer_list<std::span<const double>> key, std::size_t tableDoubles,
                   Table& unkept, Build&& build) {
    std::size_t keyDoubles = 0;
    for (const auto& part : key) keyDoubles += part.size() + 1;
    if (keyDoubles + tableDoubles > kThreadMemoDoubles) {
      build(unkept);
      return unkept;
    }
    for (const Entry& entry : entries_) {
      if (entry.valid && entry.matches(key)) return entry.table;
    }
    Entry& entry = entries_[next_];
    next_ = (next_ + 1) % kEntries;
    entry.valid = false;  // until the build below has finished
    entry.table = Table{};
    build(entry.table);
    entry.key.clear();
    entry.key.reserve(keyDoubles);
    for (const auto& part : key) {
      entry.key.push_back(static_cast<double>(part.size()));
      entry.key.insert(entry.key.end(), part.begin(), part.end());
    }
    entry.valid = true;
    return entry.table;
  }

 private:
  struct Entry {
    bool matches(std::initializer_list<std::span<const double>> parts) const {
      std::size_t at = 0;
      for (const auto& part : parts) {
        if (at + 1 + part.size() > key.size() || key[at] != static_cast<double>(part.size()) ||
            (!part.empty() &&
             std::memcmp(key.data() + at + 1, part.data(), part.size() * sizeof(double)) != 0)) {
          return false;
        }
        at += 1 + part.size();
      }
      return at == key.size();
    }

    std::vector<double> key;  // each part's size, then its values
    Table table{};
    bool valid = false;
  };

  std::array<Entry, kEntries> entries_{};
  std::size_t next_ = 0;
};

}  // namespace swath
