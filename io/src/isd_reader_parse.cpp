// ISD bytes to a JSON document: JSON text or MessagePack, built through a SAX handler that bounds
// the nesting depth (nlohmann's MessagePack reader recurses once per level, so a hostile file
// of nested arrays would otherwise exhaust the stack).

#include <swath/error.h>
#include <swath/error_text.h>
#include <swath/isd_reader.h>

#include <string>
#include <vector>

namespace swath {
namespace {

// An ISD nests four levels deep (root, instrument_pointing, quaternions, one quaternion); this
// leaves ample room for extra metadata.
constexpr std::size_t kMaxDepth = 64;

bool isMessagePackMap(std::uint8_t first) {
  return (first >= 0x80 && first <= 0x8f) || first == 0xde || first == 0xdf;
}

// Builds the document as nlohmann's own DOM parser does, refusing to open a container deeper
// than kMaxDepth.
class BoundedDomBuilder {
 public:
  using json = nlohmann::json;

  bool null() { return place(json(nullptr)); }
  bool boolean(bool value) { return place(json(value)); }
  bool number_integer(json::number_integer_t value) { return place(json(value)); }
  bool number_unsigned(json::number_unsigned_t value) { return place(json(value)); }
  bool number_float(json::number_float_t value, const json::string_t&) {
    return place(json(value));
  }
  bool string(json::string_t& value) { return place(json(std::move(value))); }
  bool binary(json::binary_t& value) { return place(json::binary(std::move(value))); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool key(json::string_t& name) {
    key_ = std::move(name);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string&, const json::exception& error) {
    message_ = "not valid at byte " + std::to_string(position) + " (" + error.what() + ")";
    return false;
  }

  json& result() { return root_; }
  const std::string& message() const { return message_; }

 private:
  // Stores `value` where the parser is and returns where it went. Pointers to open containers
  // stay valid: a container only grows while it is the innermost one.
  json* store(json&& value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    json& parent = *open_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    json& slot = parent[key_];
    slot = std::move(value);
    return &slot;
  }
  bool place(json&& value) {
    store(std::move(value));
    return true;
  }
  bool open(json&& container) {
    if (open_.size() >= kMaxDepth) {
      message_ = "nested deeper than " + std::to_string(kMaxDepth) + " levels";
      return false;
    }
    open_.push_back(store(std::move(container)));
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }

  json root_;
  std::vector<json*> open_;
  std::string key_;
  std::string message_;
};

}  // namespace

nlohmann::json parseIsdBytes(std::span<const std::uint8_t> bytes, std::string_view sourceName) {
  const std::string source(sourceName);
  if (bytes.empty()) {
    throw Error(Error::ISD_NOT_SUPPORTED, escapedControls(source + ": the ISD file is empty."),
                "swath::readIsd");
  }
  const bool messagePack = isMessagePackMap(bytes.front());
  BoundedDomBuilder builder;
  bool ok = false;
  try {
    ok = nlohmann::json::sax_parse(bytes.begin(), bytes.end(), &builder,
                                   messagePack ? nlohmann::json::input_format_t::msgpack
                                               : nlohmann::json::input_format_t::json);
  } catch (const nlohmann::json::exception& error) {
    // Raised outside the SAX callbacks (e.g. a MessagePack map key that is not a string).
    ok = false;
    if (builder.message().empty()) {
      throw Error(Error::ISD_NOT_SUPPORTED,
                  escapedControls(source + ": not a valid " +
                                          (messagePack ? "MessagePack" : "JSON") + " document (" +
                                          error.what() + ")."),
                  "swath::readIsd");
    }
  }
  if (!ok) {
    const std::string why = builder.message().empty() ? "unreadable" : builder.message();
    // nlohmann quotes the bytes it last read, escaping C0 controls but not DEL.
    throw Error(Error::ISD_NOT_SUPPORTED,
                escapedControls(source + ": not a valid " +
                                        (messagePack ? "MessagePack" : "JSON") + " document: " +
                                        why + "."),
                "swath::readIsd");
  }
  return std::move(builder.result());
}

}  // namespace swath
