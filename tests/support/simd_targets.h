#pragma once
// Runs a test body once under every SIMD target this machine has (simd_target.h), then goes
// back to the target that was in use.

#include <gtest/gtest.h>
#include <swath/simd_target.h>

#include <string>

namespace swath::test {

template <class Body>
void forEachSimdTarget(Body&& body) {
  const std::string before = simdTargetName();
  for (const std::string& target : availableSimdTargets()) {
    SCOPED_TRACE("SIMD target " + target);
    setSimdTarget(target);
    ASSERT_EQ(simdTargetName(), target);
    body(target);
  }
  setSimdTarget(before);
}

}  // namespace swath::test
