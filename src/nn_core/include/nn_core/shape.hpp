#pragma once
// Tensor shapes: up to four dimensions, stored inline so creating a tensor allocates no shape.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace nn_core {

/// The dimensions of a row-major tensor; rank 0 is a scalar with one element.
class Shape {
 public:
  static constexpr int kMaxRank = 4;

  Shape() = default;
  /// Throws std::invalid_argument for more than kMaxRank dimensions or a negative dimension.
  Shape(std::initializer_list<int64_t> dims);
  explicit Shape(const std::vector<int64_t>& dims);

  int rank() const { return rank_; }
  int64_t operator[](int axis) const { return dims_[axis]; }
  int64_t numel() const;
  /// The last dimension (1 for a scalar).
  int64_t back() const { return rank_ == 0 ? 1 : dims_[rank_ - 1]; }
  /// Product of all dimensions before `axis`.
  int64_t outer(int axis) const;
  /// Product of all dimensions after `axis`.
  int64_t inner(int axis) const;
  /// Maps a possibly negative axis (-1 = last) into [0, rank); throws if out of range.
  int normalize_axis(int axis) const;
  /// The same shape with dimension `axis` replaced.
  Shape with(int axis, int64_t size) const;
  /// The same shape without dimension `axis`.
  Shape without(int axis) const;
  std::vector<int64_t> to_vector() const;
  /// Human-readable form, e.g. "[64, 25]".
  std::string str() const;

  bool operator==(const Shape& other) const;
  bool operator!=(const Shape& other) const { return !(*this == other); }

 private:
  std::array<int64_t, kMaxRank> dims_{};
  int rank_ = 0;
};

}  // namespace nn_core
