#pragma once
// Printing judged expectations: the lines `formsim run` prints, and the number formats
// `formsim check` shares with it.

#include <formsim/scenarios/expectation.hpp>

#include <cstdio>
#include <span>
#include <string>

namespace formsim::app {

/// "0.00412" (6 significant digits), or "-" when there is no value.
std::string formatMeasured(const std::optional<double>& value);
/// "+0.00588" / "-0.002", or "-" when there is no margin.
std::string formatMargin(const std::optional<double>& margin);
/// "pass", "FAIL" or "skip".
const char* verdictWord(const scenarios::ExpectationResult& result);

/// One line per expectation ("  pass  name: measured 0.004, threshold 0.01, margin +0.006")
/// under a heading; nothing when there are none.
void printExpectations(std::span<const scenarios::ExpectationResult> results, std::FILE* out);

/// For `formsim run`: prints every failed expectation to stderr ("formsim run: FILE:
/// expectation failed: NAME: measured ..., threshold ..., margin ...") and returns
/// kExitFailure if any failed, kExitOk otherwise.
int reportFailedExpectations(const std::string& scenarioPath,
                             std::span<const scenarios::ExpectationResult> results);

}  // namespace formsim::app
