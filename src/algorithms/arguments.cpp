// Argument checks with messages that name the function and the argument.
#include "heeltoe/algorithms/arguments.hpp"

#include <cmath>

namespace heeltoe {

void check_vector(ConstVectorRef x, int expected_size, const char* argument, const char* function) {
  if (x.size() != expected_size)
    throw ArgumentError(std::string(function) + ": " + argument + " has size " + std::to_string(x.size()) +
                        ", expected " + std::to_string(expected_size));
  // x_i · 0 is 0 for a finite x_i and NaN for ±inf or NaN: one branch-free pass (this check runs in every
  // right-hand side), then the culprit's index only when one is not finite.
  double zero_if_finite = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) zero_if_finite += x[i] * 0.0;
  if (zero_if_finite == 0.0) return;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw ArgumentError(std::string(function) + ": " + argument + "[" + std::to_string(i) + "] is not finite");
}

void check_index(int index, int count, const char* what, const char* function) {
  if (index < 0 || index >= count)
    throw ArgumentError(std::string(function) + ": " + what + " index " + std::to_string(index) +
                        " does not exist (the model has " + std::to_string(count) + ")");
}

void check_matrix_size(Eigen::Index rows, Eigen::Index cols, Eigen::Index expected_rows, Eigen::Index expected_cols,
                       const char* argument, const char* function) {
  if (rows != expected_rows || cols != expected_cols)
    throw ArgumentError(std::string(function) + ": " + argument + " is " + std::to_string(rows) + " x " +
                        std::to_string(cols) + ", expected " + std::to_string(expected_rows) + " x " +
                        std::to_string(expected_cols));
}

}  // namespace heeltoe
