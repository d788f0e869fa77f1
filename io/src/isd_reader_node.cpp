#include "isd_reader_node.h"

#include <swath/error.h>
#include <swath/error_text.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>

namespace swath::isd_reader {
namespace {

std::string countRange(std::size_t minCount, std::size_t maxCount, std::string_view what) {
  std::ostringstream out;
  out << "an array of ";
  if (minCount == maxCount) {
    out << minCount;
  } else if (maxCount == std::numeric_limits<std::size_t>::max()) {
    out << "at least " << minCount;
  } else {
    out << minCount << " to " << maxCount;
  }
  out << ' ' << what;
  return out.str();
}

}  // namespace

std::string describe(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: {
      std::ostringstream out;
      out.precision(17);
      if (value.is_number_float()) {
        out << value.get<double>();
      } else if (value.is_number_unsigned()) {
        out << value.get<std::uint64_t>();
      } else {
        out << value.get<std::int64_t>();
      }
      return "the number " + out.str();
    }
    case nlohmann::json::value_t::string: {
      const auto& s = value.get_ref<const std::string&>();
      constexpr std::size_t kShown = 40;
      const std::string shown = s.size() > kShown ? s.substr(0, kShown) + "..." : s;
      return "the string " + nlohmann::json(shown).dump(-1, ' ', true,
                                                        nlohmann::json::error_handler_t::replace);
    }
    case nlohmann::json::value_t::array:
      return "an array of " + std::to_string(value.size()) + " elements";
    case nlohmann::json::value_t::object:
      return "an object with " + std::to_string(value.size()) + " keys";
    case nlohmann::json::value_t::binary: return "binary data";
    case nlohmann::json::value_t::discarded: return "a discarded value";
  }
  return "an unknown value";
}

std::string pointerToken(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

const nlohmann::json& Node::json() const { return present("a value"); }

void Node::fail(std::string_view expected) const {
  const std::string where = pointer_.empty() ? std::string("the document root") : pointer_;
  const std::string found = value_ == nullptr ? "nothing (the key is missing)" : describe(*value_);
  throw Error(Error::ISD_NOT_SUPPORTED,
              escapedControls(*source_ + ": " + where + ": expected " + std::string(expected) +
                              ", got " + found + "."),
              "swath::readIsd");
}

const nlohmann::json& Node::present(std::string_view expected) const {
  if (value_ == nullptr) fail(expected);
  return *value_;
}

void Node::requireObject(std::string_view what) const {
  if (!present(what).is_object()) fail(what);
}

Node Node::at(std::string_view key) const {
  const std::string child = pointer_ + "/" + pointerToken(key);
  requireObject("an object with the key \"" + std::string(key) + "\"");
  const auto it = value_->find(key);
  return Node(it == value_->end() ? nullptr : &*it, child, *source_);
}

std::optional<Node> Node::find(std::string_view key) const {
  Node child = at(key);
  if (child.value_ == nullptr) return std::nullopt;
  return child;
}

Node Node::element(std::size_t index) const {
  const nlohmann::json& array = present("an array");
  const std::string child = pointer_ + "/" + std::to_string(index);
  if (!array.is_array() || index >= array.size()) fail("an array with element " + std::to_string(index));
  return Node(&array[index], child, *source_);
}

std::size_t Node::arraySize(std::string_view what) const {
  const nlohmann::json& value = present(what);
  if (!value.is_array()) fail(what);
  return value.size();
}

double Node::number() const {
  constexpr std::string_view kWhat = "a finite number";
  const nlohmann::json& value = present(kWhat);
  if (!value.is_number()) fail(kWhat);
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(kWhat);
  return v;
}

double Node::positiveNumber() const {
  const double v = number();
  if (!(v > 0.0)) fail("a positive number");
  return v;
}

int Node::integer() const {
  constexpr std::string_view kWhat = "an integer";
  const nlohmann::json& value = present(kWhat);
  constexpr auto kMin = static_cast<double>(std::numeric_limits<int>::min());
  constexpr auto kMax = static_cast<double>(std::numeric_limits<int>::max());
  if (value.is_number_unsigned()) {
    if (value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
      fail(kWhat);
    }
    return static_cast<int>(value.get<std::uint64_t>());
  }
  if (value.is_number_integer()) {
    const auto v = value.get<std::int64_t>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) fail(kWhat);
    return static_cast<int>(v);
  }
  if (value.is_number_float()) {
    // ALE writes some counts as 1.0.
    const double v = value.get<double>();
    if (!std::isfinite(v) || std::trunc(v) != v || v < kMin || v > kMax) fail(kWhat);
    return static_cast<int>(v);
  }
  fail(kWhat);
}

int Node::positiveInteger() const {
  const int v = integer();
  if (v <= 0) fail("a positive integer");
  return v;
}

std::string Node::string() const {
  constexpr std::string_view kWhat = "a string";
  const nlohmann::json& value = present(kWhat);
  if (!value.is_string()) fail(kWhat);
  return value.get<std::string>();
}

std::vector<double> Node::numbers(std::size_t minCount, std::size_t maxCount,
                                  std::string_view what) const {
  const std::string expected = countRange(minCount, maxCount, what);
  const std::size_t size = arraySize(expected);
  if (size < minCount || size > maxCount) fail(expected);
  std::vector<double> out;
  out.reserve(size);
  for (std::size_t i = 0; i < size; ++i) out.push_back(element(i).number());
  return out;
}

std::vector<int> Node::integers() const {
  const std::size_t size = arraySize("an array of integers");
  std::vector<int> out;
  out.reserve(size);
  for (std::size_t i = 0; i < size; ++i) out.push_back(element(i).integer());
  return out;
}

std::vector<double> Node::rows(std::size_t width, double scale) const {
  const std::string rowWhat = countRange(width, width, "finite numbers");
  const std::size_t size = arraySize("an array of rows, each " + rowWhat);
  std::vector<double> out;
  out.reserve(size * width);
  for (std::size_t i = 0; i < size; ++i) {
    const Node row = element(i);
    if (row.arraySize(rowWhat) != width) row.fail(rowWhat);
    for (std::size_t k = 0; k < width; ++k) out.push_back(row.element(k).number() * scale);
  }
  return out;
}

}  // namespace swath::isd_reader
