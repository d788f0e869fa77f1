#pragma once
// A value of the ISD being read, with its JSON pointer: every accessor either returns a valid
// value or throws a swath::Error saying where (source and pointer), what was expected and what
// was found.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swath::isd_reader {

class Node {
 public:
  /// `value` may be nullptr: a required key that is missing, reported when it is read.
  Node(const nlohmann::json* value, std::string pointer, const std::string& source)
      : value_(value), pointer_(std::move(pointer)), source_(&source) {}

  const std::string& pointer() const { return pointer_; }
  const nlohmann::json& json() const;

  /// The member `key` (which may be missing); this node must be an object.
  Node at(std::string_view key) const;
  /// The member `key` when present; this node must be an object.
  std::optional<Node> find(std::string_view key) const;
  /// Element `index` of this array.
  Node element(std::size_t index) const;

  /// Throws the error for this node: "<source>: <pointer>: expected <expected>, got <found>."
  [[noreturn]] void fail(std::string_view expected) const;

  void requireObject(std::string_view what) const;
  std::size_t arraySize(std::string_view what) const;

  double number() const;
  double positiveNumber() const;
  int integer() const;
  int positiveInteger() const;
  std::string string() const;
  /// An array of `minCount` to `maxCount` finite numbers.
  std::vector<double> numbers(std::size_t minCount, std::size_t maxCount,
                              std::string_view what = "finite numbers") const;
  /// An array of integers (NAIF codes).
  std::vector<int> integers() const;
  /// An array of arrays of `width` finite numbers, flattened, each multiplied by `scale`.
  std::vector<double> rows(std::size_t width, double scale = 1.0) const;

 private:
  const nlohmann::json& present(std::string_view expected) const;

  const nlohmann::json* value_;
  std::string pointer_;
  const std::string* source_;
};

/// What a JSON value is, for messages: "null", "the number 2.5", "an array of 3 elements", ...
std::string describe(const nlohmann::json& value);

/// `key` as a JSON pointer reference token (RFC 6901: '~' -> "~0", '/' -> "~1").
std::string pointerToken(std::string_view key);

}  // namespace swath::isd_reader
