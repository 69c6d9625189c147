#include "nn_core/shape.hpp"

#include <sstream>
#include <stdexcept>

namespace nn_core {

namespace {
template <class Range>
void assign_dims(const Range& dims, std::array<int64_t, Shape::kMaxRank>& out, int& rank) {
  if (dims.size() > static_cast<size_t>(Shape::kMaxRank)) {
    throw std::invalid_argument("Shape: at most " + std::to_string(Shape::kMaxRank) +
                                " dimensions supported, got " + std::to_string(dims.size()));
  }
  rank = 0;
  for (int64_t d : dims) {
    if (d < 0) {
      throw std::invalid_argument("Shape: dimension " + std::to_string(rank) +
                                  " must be >= 0, got " + std::to_string(d));
    }
    out[rank++] = d;
  }
}
}  // namespace

Shape::Shape(std::initializer_list<int64_t> dims) {
  assign_dims(dims, dims_, rank_);
}

Shape::Shape(const std::vector<int64_t>& dims) {
  assign_dims(dims, dims_, rank_);
}

int64_t Shape::numel() const {
  int64_t n = 1;
  for (int i = 0; i < rank_; ++i) n *= dims_[i];
  return n;
}

int64_t Shape::outer(int axis) const {
  int64_t n = 1;
  for (int i = 0; i < axis; ++i) n *= dims_[i];
  return n;
}

int64_t Shape::inner(int axis) const {
  int64_t n = 1;
  for (int i = axis + 1; i < rank_; ++i) n *= dims_[i];
  return n;
}

int Shape::normalize_axis(int axis) const {
  const int normalized = axis < 0 ? axis + rank_ : axis;
  if (normalized < 0 || normalized >= rank_) {
    throw std::invalid_argument("axis " + std::to_string(axis) + " out of range for shape " +
                                str());
  }
  return normalized;
}

Shape Shape::with(int axis, int64_t size) const {
  Shape result = *this;
  result.dims_[normalize_axis(axis)] = size;
  return result;
}

Shape Shape::without(int axis) const {
  const int a = normalize_axis(axis);
  Shape result;
  for (int i = 0; i < rank_; ++i) {
    if (i != a) result.dims_[result.rank_++] = dims_[i];
  }
  return result;
}

std::vector<int64_t> Shape::to_vector() const {
  return std::vector<int64_t>(dims_.begin(), dims_.begin() + rank_);
}

std::string Shape::str() const {
  std::ostringstream out;
  out << '[';
  for (int i = 0; i < rank_; ++i) out << (i ? ", " : "") << dims_[i];
  out << ']';
  return out.str();
}

bool Shape::operator==(const Shape& other) const {
  if (rank_ != other.rank_) return false;
  for (int i = 0; i < rank_; ++i) {
    if (dims_[i] != other.dims_[i]) return false;
  }
  return true;
}

}  // namespace nn_core
