#pragma once
/// swath::Warning and swath::WarningList replace csm::Warning and csm::WarningList: the seed's
/// ISD getters append one when a key is missing or unusable and return the documented default.

#include <list>
#include <string>

namespace swath {

class Warning {
 public:
  /// The kinds of csm::Warning, in the CSM API's order and values.
  enum WarningType {
    UNKNOWN_WARNING = 1,
    DATA_NOT_AVAILABLE,
    PRECISION_NOT_MET,
    NEGATIVE_PRECISION,
    IMAGE_COORD_OUT_OF_BOUNDS,
    IMAGE_ID_TOO_LONG,
    NO_INTERSECTION,
    DEPRECATED_FUNCTION
  };

  Warning(WarningType type, std::string message, std::string function)
      : type_(type), message_(std::move(message)), function_(std::move(function)) {}

  WarningType getWarning() const { return type_; }
  const std::string& getMessage() const { return message_; }
  const std::string& getFunction() const { return function_; }

 private:
  WarningType type_;
  std::string message_;
  std::string function_;
};

using WarningList = std::list<Warning>;

}  // namespace swath
