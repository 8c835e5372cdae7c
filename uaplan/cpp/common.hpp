// Types and helpers shared by the compiled kernel's files (one per concept, each named after its
// Python twin in uaplan/; kernel.cpp is the module that binds them).
#pragma once

#include <string>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

namespace uaplan {

using Eigen::Index;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXd;
using IndexVector = std::vector<Index>;

// An unknown kind code raises: no branch reads it as another kind.
inline void check_code(int code, int count, const char* what) {
  if (code < 0 || code >= count)
    throw std::invalid_argument(std::string("unknown ") + what + " code " + std::to_string(code));
}

// Step or stage loops look for a pending Ctrl-C (Python's signal handler) this often.
constexpr Index kSignalInterval = 256;

// Throws (as the Python exception) when Python has a pending signal such as SIGINT; defined in
// kernel.cpp, the one file that includes Python's headers.
void check_signals();

}  // namespace uaplan
