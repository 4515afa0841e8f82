#pragma once
// JUnit XML for CI systems: <testsuites>, one <testsuite> per scenario file, one
// <testcase> per expectation per seed, with <failure>, <error> or <skipped>.

#include <string>
#include <string_view>
#include <vector>

namespace formsim::app {

struct JUnitCase {
  enum class Outcome { kPass, kFailure, kError, kSkipped };
  std::string name;
  std::string classname;
  std::string file;
  Outcome outcome = Outcome::kPass;
  std::string message;  ///< the failure's, error's or skip's message attribute
  std::string output;   ///< <system-out>: the measured value, threshold and margin
};

struct JUnitSuite {
  std::string name;
  std::string file;
  std::vector<JUnitCase> cases;
};

/// Text as XML character data or attribute value: & < > " ' escaped, and characters XML
/// 1.0 does not allow (control characters but tab, line feed and carriage return)
/// replaced with U+FFFD.
std::string xmlEscape(std::string_view text);

/// The whole document. Deterministic: no times or host names, so two checks of the same
/// scenarios and seeds give the same bytes.
std::string junitXml(std::string_view name, const std::vector<JUnitSuite>& suites);

}  // namespace formsim::app
