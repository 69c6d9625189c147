cmake_minimum_required(VERSION 3.16)
project(ddpm_policy VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes the C compiler

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(nn_core CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(ddpm_policy
  src/checkpoint.cpp
  src/config.cpp
  src/config_fields.cpp
  src/diffusion_planner.cpp
  src/diffusion_transformer.cpp
  src/executor.cpp
  src/hdf5_trajectories.cpp
  src/mlp_bc.cpp
  src/noise_schedule.cpp
  src/normalizer.cpp
  src/random.cpp
  src/sampler.cpp
  src/training.cpp
  src/trajectory.cpp
  src/window_dataset.cpp
)
add_library(ddpm_policy::ddpm_policy ALIAS ddpm_policy)
target_compile_options(ddpm_policy PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(ddpm_policy PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# PUBLIC: hdf5_handle.hpp, a public header, includes <hdf5.h>
target_link_libraries(ddpm_policy PUBLIC nn_core::nn_core hdf5::hdf5)
set_target_properties(ddpm_policy PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(CLI11 CONFIG REQUIRED)
add_executable(ddpm_train apps/ddpm_train.cpp)
target_link_libraries(ddpm_train PRIVATE ddpm_policy CLI11::CLI11)
target_compile_options(ddpm_train PRIVATE -Wall -Wextra -Wpedantic)
add_executable(ddpm_bench bench/ddpm_bench.cpp)
target_link_libraries(ddpm_bench PRIVATE ddpm_policy)
target_compile_options(ddpm_bench PRIVATE -Wall -Wextra -Wpedantic)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ddpm_train ddpm_bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ddpm_policy EXPORT ddpm_policyTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ddpm_policyTargets NAMESPACE ddpm_policy:: DESTINATION share/ddpm_policy/cmake)
configure_package_config_file(cmake/ddpm_policyConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ddpm_policyConfig.cmake
  INSTALL_DESTINATION share/ddpm_policy/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ddpm_policyConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/ddpm_policyConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ddpm_policyConfigVersion.cmake
  DESTINATION share/ddpm_policy/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_ddpm_policy
    test/test_checkpoint.cpp
    test/test_config.cpp
    test/test_config_fields.cpp
    test/test_diffusion_planner.cpp
    test/test_diffusion_transformer.cpp
    test/test_executor.cpp
    test/test_hdf5_trajectories.cpp
    test/test_learning.cpp
    test/test_mlp_bc.cpp
    test/test_noise_schedule.cpp
    test/test_normalizer.cpp
    test/test_sampler.cpp
    test/test_training.cpp
    test/test_window_dataset.cpp
  )
  target_link_libraries(test_ddpm_policy PRIVATE ddpm_policy hdf5::hdf5 GTest::gtest_main
    GTest::gmock)
  gtest_discover_tests(test_ddpm_policy DISCOVERY_TIMEOUT 60)
endif()
