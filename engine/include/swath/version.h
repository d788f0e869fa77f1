#pragma once
/// The version of this swath build, for `swath --version` and benchmark reports.

#include <string>

namespace swath {

std::string versionString();

}  // namespace swath
