// JUnit XML for CI systems: one <testsuite> per scenario file, one <testcase> per expectation of
// each case (classname "SCENARIO.CASE", name the expectation), <failure> with what was measured.
#pragma once

#include <string>
#include <vector>

#include "expect/case_check.h"

namespace mvdc::expect {

std::string junit_xml(const std::vector<CaseResult>& results);

}  // namespace mvdc::expect
