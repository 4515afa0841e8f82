#pragma once
// plain_consensus: a scheme of this program's own, to show what a scheme is made of.
// Each robot keeps an estimate of the virtual frame and moves it by first-order
// consensus, xi_i += T gamma sum_j (xi_j - xi_i), a leader anchoring to the reference as
// well; it then steers its hand point to its slot of its own estimate, u_i = -alpha_i e_i.
// Unlike the paper's scheme it sends no rates, so on a moving reference its followers lag.

#include <formsim/engine/scheme_registry.hpp>

/// Registers "plain_consensus" (its [control.params]: gamma, 1/s). False when the name is taken.
bool registerPlainConsensus();
