#pragma once
/// Every warning that reading an ISD with the seed's getters raises, as `swath info` reports
/// them: the getters a reference user would call for the model the ISD names, in that order.

#include <swath/warning.h>

#include <nlohmann/json.hpp>

namespace swath {

/// The warnings of the seed's getters over `isd` (any JSON document; a non-object gives the
/// getters' own warnings about it). Never throws for the document's content.
WarningList isdGetterWarnings(const nlohmann::json& isd);

}  // namespace swath
