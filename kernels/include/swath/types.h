#pragma once
/// Every type that replaces a csm or ale one, in one include.

#include <swath/ecef_vector.h>
#include <swath/error.h>
#include <swath/rotation.h>
#include <swath/warning.h>
