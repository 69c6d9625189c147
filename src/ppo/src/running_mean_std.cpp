#include "ppo/running_mean_std.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ppo {

RunningMeanStd::RunningMeanStd(std::size_t size)
    : mean_(size, 0.0), var_(size, 1.0), batch_mean_(size), batch_var_(size) {}

void RunningMeanStd::update(const float* batch, std::size_t rows) {
  update_batch(batch, rows);
}
void RunningMeanStd::update(const double* batch, std::size_t rows) {
  update_batch(batch, rows);
}

template <typename T>
void RunningMeanStd::update_batch(const T* batch, std::size_t rows) {
  if (rows == 0) return;
  const std::size_t n = size();
  std::fill(batch_mean_.begin(), batch_mean_.end(), 0.0);
  std::fill(batch_var_.begin(), batch_var_.end(), 0.0);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t i = 0; i < n; ++i) batch_mean_[i] += batch[r * n + i];
  for (auto& m : batch_mean_) m /= static_cast<double>(rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t i = 0; i < n; ++i) {
      const double d = batch[r * n + i] - batch_mean_[i];
      batch_var_[i] += d * d;
    }
  const double batch_count = static_cast<double>(rows);
  const double total = count_ + batch_count;
  for (std::size_t i = 0; i < n; ++i) {
    const double delta = batch_mean_[i] - mean_[i];
    const double m2 =
        var_[i] * count_ + batch_var_[i] + delta * delta * count_ * batch_count / total;
    mean_[i] += delta * batch_count / total;
    var_[i] = m2 / total;
  }
  count_ = total;
}

void RunningMeanStd::set(std::vector<double> mean, std::vector<double> var, double count) {
  if (mean.size() != size() || var.size() != size())
    throw std::invalid_argument("RunningMeanStd::set: expected " + std::to_string(size()) +
                                " values, got mean " + std::to_string(mean.size()) + " and var " +
                                std::to_string(var.size()));
  if (!(count > 0.0))
    throw std::invalid_argument("RunningMeanStd::set: count must be > 0 (got " +
                                std::to_string(count) + ")");
  mean_ = std::move(mean);
  var_ = std::move(var);
  count_ = count;
}

}  // namespace ppo
