// A run's summary metric by name, for the runner, reliability and reproduction tests.
#pragma once

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runner/metrics.h"

namespace mvdc::test {

/// The value of metric `name` in `metrics`; a test failure and NaN when it is not there.
inline double metric(const sim::Metrics& metrics, const std::string& name) {
  for (const auto& [key, value] : metrics) {
    if (key == name) return value;
  }
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

}  // namespace mvdc::test
