#pragma once
// Running per-dimension mean and variance, merged batch by batch (Chan et al.), as gymnasium's
// and SB3's RunningMeanStd: float64, mean 0, var 1, count 1e-4 at the start.
#include <cstddef>
#include <vector>

namespace ppo {

class RunningMeanStd {
 public:
  static constexpr double kInitialCount = 1e-4;  // gymnasium / SB3 RunningMeanStd epsilon

  explicit RunningMeanStd(std::size_t size);

  std::size_t size() const { return mean_.size(); }
  /// Merges `rows` samples stored row-major in `batch` (rows x size()).
  void update(const float* batch, std::size_t rows);
  void update(const double* batch, std::size_t rows);

  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& var() const { return var_; }  // population variance
  double count() const { return count_; }
  /// Restores saved statistics; throws std::invalid_argument on a size mismatch or count <= 0.
  void set(std::vector<double> mean, std::vector<double> var, double count);

 private:
  template <typename T>
  void update_batch(const T* batch, std::size_t rows);

  std::vector<double> mean_;
  std::vector<double> var_;
  double count_ = kInitialCount;
  std::vector<double> batch_mean_;  // scratch
  std::vector<double> batch_var_;   // scratch
};

}  // namespace ppo
