#include <formsim/engine/spectrum.hpp>

#include <Eigen/Eigenvalues>

namespace formsim::engine {

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& m) {
  if (m.size() == 0) {
    return {};
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(m, /*computeEigenvectors=*/false).eigenvalues();
}

}  // namespace formsim::engine
