#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "ddpm_policy/hdf5_trajectories.hpp"

namespace ddpm_policy {
namespace {

using testing::HasSubstr;
using testing::ThrowsMessage;

void write_matrix(hid_t group, const char* name, const RowMatrix& values) {
  const hsize_t dims[2] = {static_cast<hsize_t>(values.rows()),
                           static_cast<hsize_t>(values.cols())};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t dataset =
      H5Dcreate2(group, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(dataset, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(dataset);
  H5Sclose(space);
}

void write_success(hid_t group, int success) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute =
      H5Acreate2(group, "success", H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_INT, &success);
  H5Aclose(attribute);
  H5Sclose(space);
}

/// demo_N has N+2 steps, obs value 10*N + k, action value -(10*N + k); demo_1 failed.
std::string write_dataset(const std::string& name, bool with_actions = true) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t data = H5Gcreate2(file, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (const int n : {10, 2, 1}) {
    const std::string demo = "demo_" + std::to_string(n);
    const hid_t group = H5Gcreate2(data, demo.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    RowMatrix obs(n + 2, 3);
    RowMatrix actions(n + 2, 2);
    for (int k = 0; k < n + 2; ++k) {
      obs.row(k).setConstant(10.0f * n + k);
      actions.row(k).setConstant(-(10.0f * n + k));
    }
    write_matrix(group, "obs", obs);
    if (with_actions) write_matrix(group, "actions", actions);
    write_success(group, n == 1 ? 0 : 1);
    H5Gclose(group);
  }
  H5Gclose(data);
  H5Fclose(file);
  return path;
}

TEST(Hdf5Trajectories, ReadsDemosInNumericOrder) {
  const std::string path = write_dataset("ddpm_policy_test_demos.hdf5");
  const std::vector<Trajectory> trajectories = read_hdf5_trajectories({path, false});
  ASSERT_EQ(trajectories.size(), 3u);
  EXPECT_EQ(trajectories[0].observations.rows(), 3);
  EXPECT_EQ(trajectories[1].observations.rows(), 4);
  EXPECT_EQ(trajectories[2].observations.rows(), 12);
  EXPECT_EQ(trajectories[2].observations.cols(), 3);
  EXPECT_EQ(trajectories[2].actions.cols(), 2);
  EXPECT_EQ(trajectories[2].observations(11, 2), 111.0f);
  EXPECT_EQ(trajectories[1].actions(3, 0), -23.0f);
  std::remove(path.c_str());
}

TEST(Hdf5Trajectories, KeepsOnlySuccessesWhenAsked) {
  const std::string path = write_dataset("ddpm_policy_test_successes.hdf5");
  const std::vector<Trajectory> trajectories = read_hdf5_trajectories({path, true});
  ASSERT_EQ(trajectories.size(), 2u);
  EXPECT_EQ(trajectories[0].observations(0, 0), 20.0f);
  std::remove(path.c_str());
}

TEST(Hdf5Trajectories, NamesTheMissingDataset) {
  const std::string path = write_dataset("ddpm_policy_test_no_actions.hdf5", false);
  EXPECT_THAT(
      [&] {
        read_hdf5_trajectories({path, false});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("data/demo_1: missing dataset 'actions'")));
  std::remove(path.c_str());
}

TEST(Hdf5Trajectories, RejectsFilesThatAreNotHdf5) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "ddpm_policy_test_text.hdf5").string();
  std::ofstream(path) << "not an hdf5 file";
  EXPECT_THAT(
      [&] {
        read_hdf5_trajectories({path, false});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("not a readable HDF5 file")));
  std::remove(path.c_str());
  EXPECT_THROW(read_hdf5_trajectories({path, false}), std::invalid_argument);
}

}  // namespace
}  // namespace ddpm_policy
