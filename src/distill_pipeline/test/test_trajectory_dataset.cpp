#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "distill_pipeline/trajectory_dataset.hpp"

namespace {

// This process's scratch directory, removed with everything in it when the tests end.
struct ScratchDirectory {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("dp_dataset_" + std::to_string(::getpid()));
  ~ScratchDirectory() { std::filesystem::remove_all(path); }
};

std::filesystem::path scratch(const std::string& name) {
  static const ScratchDirectory directory;
  std::filesystem::create_directories(directory.path);
  return directory.path / name;
}

ppo::Trajectory trajectory(std::uint64_t seed, std::size_t length, bool success) {
  ppo::Trajectory t;
  t.seed = seed;
  t.obs_dim = 3;
  t.act_dim = 2;
  for (std::size_t k = 0; k < length; ++k) {
    for (int i = 0; i < 3; ++i) t.observations.push_back(0.5f * k + i + seed);
    for (int i = 0; i < 2; ++i) t.actions.push_back(-0.25f * k + i);
    t.rewards.push_back(0.1f * k);
  }
  t.success = t.has_success = success;
  t.terminated = success;
  t.truncated = !success;
  return t;
}

distill_pipeline::TrajectoryDataset sample() {
  distill_pipeline::TrajectoryDataset dataset;
  dataset.env_args = R"({"env_name":"feeding","type":"assistive_sim","env_kwargs":{}})";
  dataset.trajectories = {trajectory(7, 5, true), trajectory(9, 3, false)};
  return dataset;
}

TEST(TrajectoryDataset, RoundTripsEveryStoredField) {
  const auto path = scratch("round_trip.hdf5");
  const distill_pipeline::TrajectoryDataset written = sample();
  distill_pipeline::write_trajectory_dataset(path, written);
  const distill_pipeline::TrajectoryDataset read = distill_pipeline::read_trajectory_dataset(path);
  EXPECT_EQ(read.env_args, written.env_args);
  ASSERT_EQ(read.trajectories.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const ppo::Trajectory& a = written.trajectories[i];
    const ppo::Trajectory& b = read.trajectories[i];
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.obs_dim, b.obs_dim);
    EXPECT_EQ(a.act_dim, b.act_dim);
    EXPECT_EQ(a.observations, b.observations);
    EXPECT_EQ(a.actions, b.actions);
    EXPECT_EQ(a.rewards, b.rewards);
    EXPECT_EQ(a.success, b.success);
    EXPECT_EQ(a.terminated, b.terminated);
  }
  std::filesystem::remove(path);
}

// The first Python interpreter that can import h5py: PATH's python3, then Debian's (a pyenv or
// virtualenv python3 on PATH may lack python3-h5py); empty if none.
std::string python_with_h5py() {
  for (const std::string python : {"python3", "/usr/bin/python3"}) {
    if (std::system((python + " -c 'import h5py' > /dev/null 2>&1").c_str()) == 0) return python;
  }
  return "";
}

TEST(TrajectoryDataset, IsReadableWithH5pyInRobomimicLayout) {
  const std::string python = python_with_h5py();
  if (python.empty()) {
    GTEST_SKIP() << "python3-h5py is not installed; skipping the h5py layout check";
  }
  const auto path = scratch("h5py.hdf5");
  distill_pipeline::write_trajectory_dataset(path, sample());
  const auto script = scratch("check.py");
  std::ofstream(script) << R"(import h5py, json, sys
f = h5py.File(sys.argv[1], 'r')
d = f['data']
assert d.attrs['total'] == 8, d.attrs['total']
assert json.loads(d.attrs['env_args'])['env_name'] == 'feeding'
assert sorted(d.keys()) == ['demo_0', 'demo_1']
g = d['demo_0']
assert g['obs'].shape == (5, 3) and g['obs'].dtype == 'float32'
assert g['actions'].shape == (5, 2)
assert g['rewards'].shape == (5,)
assert list(g['dones'][:]) == [0, 0, 0, 0, 1]
assert g.attrs['success'] == 1 and g.attrs['seed'] == 7 and g.attrs['num_samples'] == 5
assert d['demo_1'].attrs['success'] == 0
assert abs(g['obs'][1, 2] - (0.5 + 2 + 7)) < 1e-6
)";
  EXPECT_EQ(std::system((python + " " + script.string() + " " + path.string()).c_str()), 0);
  std::filesystem::remove(path);
  std::filesystem::remove(script);
}

TEST(TrajectoryDataset, EqualDatasetsGiveEqualFiles) {
  const auto first = scratch("first.hdf5");
  const auto second = scratch("second.hdf5");
  distill_pipeline::write_trajectory_dataset(first, sample());
  distill_pipeline::write_trajectory_dataset(second, sample());
  const auto bytes = [](const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(first), bytes(second));
  std::filesystem::remove(first);
  std::filesystem::remove(second);
}

TEST(TrajectoryDataset, RejectsInconsistentTrajectoriesWithoutTouchingTheTarget) {
  const auto path = scratch("bad.hdf5");
  std::filesystem::remove(path);
  distill_pipeline::TrajectoryDataset dataset = sample();
  dataset.trajectories[1].actions.pop_back();
  EXPECT_THAT([&] { distill_pipeline::write_trajectory_dataset(path, dataset); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("demo_1: actions must hold length x act_dim = 3 x 2")));
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(TrajectoryDataset, NamesTheFileAndWhatIsWrongWhenReading) {
  const auto missing = scratch("missing.hdf5");
  EXPECT_THAT([&] { distill_pipeline::read_trajectory_dataset(missing); },
              testing::ThrowsMessage<std::invalid_argument>(testing::AllOf(
                  testing::HasSubstr("missing.hdf5"), testing::HasSubstr("no such file"))));
  const auto garbage = scratch("garbage.hdf5");
  std::ofstream(garbage) << "not hdf5";
  EXPECT_THAT(
      [&] { distill_pipeline::read_trajectory_dataset(garbage); },
      testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("not an HDF5 file")));
  std::filesystem::remove(garbage);
}

}  // namespace
