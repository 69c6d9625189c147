#include "distill_pipeline/trajectory_dataset.hpp"

#include <hdf5.h>

#include <numeric>
#include <stdexcept>
#include <system_error>

#include "ddpm_policy/hdf5_handle.hpp"
#include "eval/atomic_file.hpp"

namespace distill_pipeline {

namespace {

using ddpm_policy::Hdf5Handle;
using ddpm_policy::QuietHdf5Errors;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error(what);
}

// A creation property list without modification times, so that equal datasets give equal bytes
// (the manifest's checksums then reproduce across runs).
Hdf5Handle untimed(hid_t property_class) {
  Hdf5Handle properties(H5Pcreate(property_class), H5Pclose);
  H5Pset_obj_track_times(properties.get(), false);
  return properties;
}

hid_t create_group(hid_t parent, const char* name) {
  const Hdf5Handle properties = untimed(H5P_GROUP_CREATE);
  return H5Gcreate2(parent, name, H5P_DEFAULT, properties.get(), H5P_DEFAULT);
}

void write_matrix(hid_t group, const char* name, hid_t type, const void* data, hsize_t rows,
                  hsize_t cols, const std::string& where) {
  const hsize_t dims[2] = {rows, cols};
  Hdf5Handle space(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
  const Hdf5Handle properties = untimed(H5P_DATASET_CREATE);
  Hdf5Handle dataset(
      H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
      H5Dclose);
  if (!dataset.valid()) throw std::runtime_error(where + ": cannot create dataset " + name);
  check(H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        where + ": cannot write dataset " + name);
}

void write_scalar_attribute(hid_t object, const char* name, hid_t type, const void* value,
                            const std::string& where) {
  Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Hdf5Handle attribute(H5Acreate2(object, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                       H5Aclose);
  if (!attribute.valid()) throw std::runtime_error(where + ": cannot create attribute " + name);
  check(H5Awrite(attribute.get(), type, value), where + ": cannot write attribute " + name);
}

void write_text_attribute(hid_t object, const char* name, const std::string& text,
                          const std::string& where) {
  Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type.get(), H5T_VARIABLE), where + ": string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), where + ": string type");
  const char* pointer = text.c_str();
  write_scalar_attribute(object, name, type.get(), &pointer, where);
}

void validate(const ppo::Trajectory& t, std::size_t index) {
  const std::string where = "trajectory dataset: demo_" + std::to_string(index);
  const std::size_t length = t.length();
  if (length == 0) throw std::invalid_argument(where + " has no steps");
  if (t.obs_dim == 0 || t.observations.size() != length * t.obs_dim) {
    throw std::invalid_argument(
        where + ": observations must hold length x obs_dim = " + std::to_string(length) + " x " +
        std::to_string(t.obs_dim) + " values (got " + std::to_string(t.observations.size()) + ")");
  }
  if (t.act_dim == 0 || t.actions.size() != length * t.act_dim) {
    throw std::invalid_argument(
        where + ": actions must hold length x act_dim = " + std::to_string(length) + " x " +
        std::to_string(t.act_dim) + " values (got " + std::to_string(t.actions.size()) + ")");
  }
}

}  // namespace

void write_trajectory_dataset(const std::filesystem::path& path, const TrajectoryDataset& dataset) {
  for (std::size_t i = 0; i < dataset.trajectories.size(); ++i)
    validate(dataset.trajectories[i], i);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path temporary = eval::temporary_sibling(path);
  const std::string where = "trajectory dataset " + path.string();
  QuietHdf5Errors quiet;
  try {
    Hdf5Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                    H5Fclose);
    if (!file.valid()) throw std::runtime_error(where + ": cannot create " + temporary.string());
    Hdf5Handle data(create_group(file.get(), "data"), H5Gclose);
    std::int64_t total = 0;
    for (std::size_t i = 0; i < dataset.trajectories.size(); ++i) {
      const ppo::Trajectory& t = dataset.trajectories[i];
      const std::string name = "demo_" + std::to_string(i);
      Hdf5Handle demo(create_group(data.get(), name.c_str()), H5Gclose);
      if (!demo.valid()) throw std::runtime_error(where + ": cannot create group " + name);
      const hsize_t length = t.length();
      write_matrix(demo.get(), "obs", H5T_NATIVE_FLOAT, t.observations.data(), length, t.obs_dim,
                   where);
      write_matrix(demo.get(), "actions", H5T_NATIVE_FLOAT, t.actions.data(), length, t.act_dim,
                   where);
      write_matrix(demo.get(), "rewards", H5T_NATIVE_FLOAT, t.rewards.data(), length, 0, where);
      std::vector<std::uint8_t> dones(length, 0);
      dones.back() = 1;
      write_matrix(demo.get(), "dones", H5T_NATIVE_UINT8, dones.data(), length, 0, where);
      const std::uint8_t success = t.success;
      const std::uint8_t terminated = t.terminated;
      const std::int64_t num_samples = static_cast<std::int64_t>(length);
      write_scalar_attribute(demo.get(), "success", H5T_NATIVE_UINT8, &success, where);
      write_scalar_attribute(demo.get(), "terminated", H5T_NATIVE_UINT8, &terminated, where);
      write_scalar_attribute(demo.get(), "seed", H5T_NATIVE_UINT64, &t.seed, where);
      write_scalar_attribute(demo.get(), "num_samples", H5T_NATIVE_INT64, &num_samples, where);
      total += num_samples;
    }
    write_scalar_attribute(data.get(), "total", H5T_NATIVE_INT64, &total, where);
    write_text_attribute(data.get(), "env_args", dataset.env_args, where);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::filesystem::rename(temporary, path);
}

namespace {

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path)
      : where_("trajectory dataset " + path.string()) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(where_ + ": " + what);
  }

  // Reads a (rows, cols) or, with cols == 0, a (rows) dataset of `type` into `out`.
  template <typename T>
  void dataset(hid_t group, const std::string& group_name, const char* name, hid_t type,
               hsize_t rows, hsize_t cols, std::vector<T>& out,
               hsize_t* read_cols = nullptr) const {
    const std::string full = group_name + "/" + name;
    Hdf5Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail("missing dataset " + full);
    Hdf5Handle space(H5Dget_space(set.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 0};
    const int expected_rank = (cols == 0 && read_cols == nullptr) ? 1 : 2;
    if (rank != expected_rank) {
      fail(full + " must have rank " + std::to_string(expected_rank) + " (got " +
           std::to_string(rank) + ")");
    }
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    if (read_cols != nullptr) *read_cols = dims[1];
    if (dims[0] != rows || (expected_rank == 2 && read_cols == nullptr && dims[1] != cols)) {
      fail(full + " has shape (" + std::to_string(dims[0]) +
           (expected_rank == 2 ? ", " + std::to_string(dims[1]) : std::string()) + "), expected " +
           std::to_string(rows) + " rows (num_samples)");
    }
    out.resize(dims[0] * (expected_rank == 2 ? dims[1] : 1));
    if (H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
      fail("cannot read " + full);
    }
  }

  template <typename T>
  T scalar_attribute(hid_t object, const std::string& object_name, const char* name,
                     hid_t type) const {
    if (H5Aexists(object, name) <= 0) fail(object_name + " lacks attribute " + name);
    Hdf5Handle attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
    T value{};
    if (H5Aread(attribute.get(), type, &value) < 0) {
      fail("cannot read attribute " + object_name + "." + name);
    }
    return value;
  }

  std::string text_attribute(hid_t object, const std::string& object_name, const char* name) const {
    if (H5Aexists(object, name) <= 0) fail(object_name + " lacks attribute " + name);
    Hdf5Handle attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
    Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    char* text = nullptr;
    if (H5Aread(attribute.get(), type.get(), &text) < 0 || text == nullptr) {
      fail("attribute " + object_name + "." + name + " is not variable-length text");
    }
    std::string out(text);
    H5free_memory(text);
    return out;
  }

 private:
  std::string where_;
};

}  // namespace

TrajectoryDataset read_trajectory_dataset(const std::filesystem::path& path) {
  const Reader reader(path);
  if (!std::filesystem::is_regular_file(path)) reader.fail("no such file");
  QuietHdf5Errors quiet;
  Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) reader.fail("not an HDF5 file");
  if (H5Lexists(file.get(), "data", H5P_DEFAULT) <= 0) reader.fail("missing group data");
  Hdf5Handle data(H5Gopen2(file.get(), "data", H5P_DEFAULT), H5Gclose);
  if (!data.valid()) reader.fail("data is not a group");
  TrajectoryDataset dataset;
  dataset.env_args = reader.text_attribute(data.get(), "data", "env_args");
  const auto total =
      reader.scalar_attribute<std::int64_t>(data.get(), "data", "total", H5T_NATIVE_INT64);
  H5G_info_t info;
  if (H5Gget_info(data.get(), &info) < 0) reader.fail("cannot list group data");
  std::int64_t samples = 0;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const std::string name = "demo_" + std::to_string(i);
    const std::string group_name = "data/" + name;
    if (H5Lexists(data.get(), name.c_str(), H5P_DEFAULT) <= 0) {
      reader.fail("missing group " + group_name + " (data has " + std::to_string(info.nlinks) +
                  " members, expected demo_0 ... demo_" + std::to_string(info.nlinks - 1) + ")");
    }
    Hdf5Handle demo(H5Gopen2(data.get(), name.c_str(), H5P_DEFAULT), H5Gclose);
    ppo::Trajectory t;
    const auto num_samples = reader.scalar_attribute<std::int64_t>(demo.get(), group_name,
                                                                   "num_samples", H5T_NATIVE_INT64);
    if (num_samples < 1) reader.fail(group_name + ".num_samples must be >= 1");
    const hsize_t length = static_cast<hsize_t>(num_samples);
    t.seed =
        reader.scalar_attribute<std::uint64_t>(demo.get(), group_name, "seed", H5T_NATIVE_UINT64);
    t.success =
        reader.scalar_attribute<std::uint8_t>(demo.get(), group_name, "success", H5T_NATIVE_UINT8);
    t.has_success = true;
    t.terminated = reader.scalar_attribute<std::uint8_t>(demo.get(), group_name, "terminated",
                                                         H5T_NATIVE_UINT8);
    t.truncated = !t.terminated;
    hsize_t obs_dim = 0, act_dim = 0;
    reader.dataset(demo.get(), group_name, "obs", H5T_NATIVE_FLOAT, length, 0, t.observations,
                   &obs_dim);
    reader.dataset(demo.get(), group_name, "actions", H5T_NATIVE_FLOAT, length, 0, t.actions,
                   &act_dim);
    reader.dataset(demo.get(), group_name, "rewards", H5T_NATIVE_FLOAT, length, 0, t.rewards);
    std::vector<std::uint8_t> dones;
    reader.dataset(demo.get(), group_name, "dones", H5T_NATIVE_UINT8, length, 0, dones);
    t.obs_dim = obs_dim;
    t.act_dim = act_dim;
    t.episode_return = std::accumulate(t.rewards.begin(), t.rewards.end(), 0.0);
    samples += num_samples;
    dataset.trajectories.push_back(std::move(t));
  }
  if (samples != total) {
    reader.fail("data.total is " + std::to_string(total) + " but the demos hold " +
                std::to_string(samples) + " samples");
  }
  return dataset;
}

std::vector<ddpm_policy::Trajectory> learner_trajectories(const TrajectoryDataset& dataset) {
  const auto rows = [](const std::vector<float>& values, std::size_t length, std::size_t width) {
    return ddpm_policy::RowMatrix(Eigen::Map<const ddpm_policy::RowMatrix>(
        values.data(), static_cast<Eigen::Index>(length), static_cast<Eigen::Index>(width)));
  };
  std::vector<ddpm_policy::Trajectory> trajectories;
  trajectories.reserve(dataset.trajectories.size());
  for (const ppo::Trajectory& t : dataset.trajectories) {
    trajectories.push_back(
        {rows(t.observations, t.length(), t.obs_dim), rows(t.actions, t.length(), t.act_dim)});
  }
  return trajectories;
}

}  // namespace distill_pipeline
