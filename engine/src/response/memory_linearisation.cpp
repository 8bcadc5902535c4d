#include "rotorstudio/response/memory_linearisation.hpp"

#include <stdexcept>
#include <string>

namespace rotorstudio::response {

namespace {

// P: the product of every decay around the revolution, per memory variable.
Eigen::VectorXd revolutionDecay(const std::vector<Eigen::VectorXd>& decay) {
  Eigen::VectorXd around = Eigen::VectorXd::Ones(decay.front().size());
  for (const Eigen::VectorXd& d : decay)
    around.array() *= d.array();
  return around;
}

}  // namespace

Eigen::VectorXd MemoryLinearisation::periodicFactor() const {
  if (empty())
    return {};
  const Eigen::VectorXd around = revolutionDecay(decay);
  Eigen::VectorXd factor(around.size());
  for (Eigen::Index v = 0; v < around.size(); ++v)
    factor(v) = 1.0 - around(v) > kForgetsNothing ? 1.0 / (1.0 - around(v)) : 0.0;
  return factor;
}

Eigen::MatrixXd MemoryLinearisation::block(std::size_t i, std::size_t k) const {
  const std::size_t n = count();
  if (i >= n || k >= n)
    throw std::out_of_range("MemoryLinearisation::block: point index out of range");
  // The product of the decays from k + 2 to i' (i' = i after k, else i + count).
  const std::size_t last = i > k ? i : i + n;
  Eigen::VectorXd product = Eigen::VectorXd::Ones(decay.front().size());
  for (std::size_t j = k + 2; j <= last; ++j)
    product.array() *= decay[j % n].array();
  // Summed over the revolutions: i > k gets this revolution's change and the earlier ones' (weight
  // 1 + f P, which is 1 / (1 - P) where the variable forgets), i <= k the earlier ones' alone (f).
  const Eigen::VectorXd f = periodicFactor();
  const Eigen::VectorXd weight =
      i > k ? (1.0 + f.array() * revolutionDecay(decay).array()).matrix() : f;
  Eigen::MatrixXd b = output[i] * (weight.cwiseProduct(product)).asDiagonal() * input[k];
  if (i == k)
    b += direct[k];
  return b;
}

void MemoryLinearisation::validate(Eigen::Index n) const {
  const std::size_t points = count();
  if (decay.size() != points || input.size() != points || direct.size() != points)
    throw std::logic_error("MemoryLinearisation: per-point lists of different lengths");
  if (points == 0)
    return;
  const Eigen::Index m = decay.front().size();
  for (std::size_t k = 0; k < points; ++k) {
    if (output[k].rows() != n || output[k].cols() != m || decay[k].size() != m ||
        input[k].rows() != m || input[k].cols() != 2 * n || direct[k].rows() != n ||
        direct[k].cols() != 2 * n)
      throw std::logic_error("MemoryLinearisation: wrongly sized matrices at point " +
                             std::to_string(k));
  }
}

}  // namespace rotorstudio::response
