#pragma once
// Validators of numeric options whose messages say what was wrong with the value
// ("--threads: 'x' is not a number >= 0"), where CLI11's own range checks print their bounds
// as 300-digit doubles.

#include <CLI/CLI.hpp>

namespace swath::cli {

/// A finite number above zero.
CLI::Validator positiveNumber();

/// A finite number of zero or more.
CLI::Validator nonNegativeNumber();

}  // namespace swath::cli
