#include "ddpm_policy/hdf5_trajectories.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "ddpm_policy/hdf5_handle.hpp"

namespace ddpm_policy {
namespace {

herr_t collect_demo_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

/// demo_N -> N, or -1 for any other name.
long demo_number(const std::string& name) {
  const std::string prefix = "demo_";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  const std::string digits = name.substr(prefix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return -1;
  }
  return std::stol(digits);
}

RowMatrix read_matrix(hid_t group, const std::string& name, const std::string& where) {
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) {
    throw std::invalid_argument(where + ": missing dataset '" + name + "'");
  }
  Hdf5Handle dataset(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dataset.valid()) throw std::invalid_argument(where + ": '" + name + "' is not a dataset");
  Hdf5Handle space(H5Dget_space(dataset.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != 1 && rank != 2) {
    throw std::invalid_argument(where + "/" + name +
                                ": expected a 2-D (steps, features) array, got rank " +
                                std::to_string(rank));
  }
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  RowMatrix values(static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
  if (values.size() > 0 &&
      H5Dread(dataset.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw std::invalid_argument(where + "/" + name + ": cannot be read as float numbers");
  }
  return values;
}

bool read_success(hid_t group, const std::string& where) {
  if (H5Aexists(group, "success") <= 0) {
    throw std::invalid_argument(where + ": missing attribute 'success' (needed to keep successes)");
  }
  Hdf5Handle attribute(H5Aopen(group, "success", H5P_DEFAULT), H5Aclose);
  int success = 0;
  if (!attribute.valid() || H5Aread(attribute.get(), H5T_NATIVE_INT, &success) < 0) {
    throw std::invalid_argument(where + ": attribute 'success' is not an integer or boolean");
  }
  return success != 0;
}

}  // namespace

std::vector<Trajectory> read_hdf5_trajectories(const Hdf5ReadRequest& request) {
  const QuietHdf5Errors quiet;
  const std::string& path = request.path;
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw std::invalid_argument(path + ": not a readable HDF5 file");
  }
  Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw std::invalid_argument(path + ": cannot open");
  if (H5Lexists(file.get(), "data", H5P_DEFAULT) <= 0) {
    throw std::invalid_argument(path + ": missing group 'data'");
  }
  Hdf5Handle data(H5Gopen2(file.get(), "data", H5P_DEFAULT), H5Gclose);
  if (!data.valid()) throw std::invalid_argument(path + ": 'data' is not a group");

  std::vector<std::string> names;
  H5Literate(data.get(), H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_demo_name, &names);
  std::vector<std::pair<long, std::string>> demos;
  for (const std::string& name : names) {
    const long number = demo_number(name);
    if (number >= 0) demos.emplace_back(number, name);
  }
  std::sort(demos.begin(), demos.end());
  if (demos.empty()) throw std::invalid_argument(path + ": group 'data' has no demo_N entries");

  std::vector<Trajectory> trajectories;
  for (const auto& demo : demos) {
    const std::string where = path + ": data/" + demo.second;
    Hdf5Handle group(H5Gopen2(data.get(), demo.second.c_str(), H5P_DEFAULT), H5Gclose);
    if (!group.valid()) throw std::invalid_argument(where + " is not a group");
    if (request.successful_only && !read_success(group.get(), where)) continue;
    Trajectory trajectory;
    trajectory.observations = read_matrix(group.get(), "obs", where);
    trajectory.actions = read_matrix(group.get(), "actions", where);
    trajectories.push_back(std::move(trajectory));
  }
  if (trajectories.empty()) throw std::invalid_argument(path + ": no successful demo");
  validate_trajectories(trajectories, path);
  return trajectories;
}

}  // namespace ddpm_policy
