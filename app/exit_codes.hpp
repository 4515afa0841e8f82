#pragma once
// Exit codes of every formsim command.

namespace formsim::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< the run failed or an expectation failed
inline constexpr int kExitBadInput = 2;  ///< a scenario or an argument is invalid
inline constexpr int kExitInterrupted = 130;

}  // namespace formsim::app
