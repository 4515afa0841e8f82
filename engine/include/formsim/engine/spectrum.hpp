#pragma once
// Eigenvalues of a square real matrix, for the theory checks: Laplacian spectra, the
// tracking-error decay rates and the sampled estimator's spectral radius.
//
// One function in one translation unit on purpose: Eigen's general eigensolver takes
// 10 to 15 s to compile at -O3 in every file that instantiates it.

#include <Eigen/Core>

namespace formsim::engine {

/// All eigenvalues of `m` (square), in the order Eigen returns them.
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& m);

}  // namespace formsim::engine
