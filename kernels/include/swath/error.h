#pragma once
/// swath::Error replaces csm::Error: the exception every swath function throws for bad input,
/// carrying the kind of failure, a message a user can act on, and the function that raised it.

#include <stdexcept>
#include <string>

namespace swath {

class Error : public std::runtime_error {
 public:
  /// The kinds of csm::Error, in the CSM API's order and values.
  enum ErrorType {
    ALGORITHM = 1,
    BOUNDS,
    FILE_READ,
    FILE_WRITE,
    ILLEGAL_MATH_OPERATION,
    INDEX_OUT_OF_RANGE,
    INVALID_SENSOR_MODEL_STATE,
    INVALID_USE,
    ISD_NOT_SUPPORTED,
    MEMORY,
    SENSOR_MODEL_NOT_CONSTRUCTIBLE,
    SENSOR_MODEL_NOT_SUPPORTED,
    STRING_TOO_LONG,
    UNKNOWN_ERROR,
    UNSUPPORTED_FUNCTION,
    UNKNOWN_SUPPORT_DATA
  };

  Error(ErrorType type, const std::string& message, const std::string& function)
      : std::runtime_error(message), type_(type), message_(message), function_(function) {}

  ErrorType getError() const { return type_; }
  const std::string& getMessage() const { return message_; }
  const std::string& getFunction() const { return function_; }

 private:
  ErrorType type_;
  std::string message_;
  std::string function_;
};

}  // namespace swath
