cmake_minimum_required(VERSION 3.16)
project(distill_pipeline VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes the C compiler

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(nn_core CONFIG REQUIRED)
find_package(ppo CONFIG REQUIRED)
find_package(ddpm_policy CONFIG REQUIRED)
find_package(assistive_sim CONFIG REQUIRED)
find_package(eval CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(distill_pipeline
  src/cli.cpp
  src/diffusion_eval_policy.cpp
  src/episode_trace.cpp
  src/mlp_bc_eval_policy.cpp
  src/pipeline.cpp
  src/pipeline_config.cpp
  src/ppo_eval_policy.cpp
  src/progress.cpp
  src/run_comparison.cpp
  src/run_directory.cpp
  src/sha256.cpp
  src/sim_ppo_env.cpp
  src/stage_bc.cpp
  src/stage_collect.cpp
  src/stage_ddpm.cpp
  src/stage_eval.cpp
  src/stage_filter.cpp
  src/stage_ppo.cpp
  src/stage_report.cpp
  src/trajectory_dataset.cpp
  src/yaml_fields.cpp
)
add_library(distill_pipeline::distill_pipeline ALIAS distill_pipeline)
target_compile_options(distill_pipeline PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(distill_pipeline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(distill_pipeline
  PUBLIC nn_core::nn_core ppo::ppo ddpm_policy::ddpm_policy assistive_sim::assistive_sim eval::eval
         yaml-cpp
  PRIVATE hdf5::hdf5 nlohmann_json::nlohmann_json CLI11::CLI11)
include(GNUInstallDirs)
set_source_files_properties(src/cli.cpp PROPERTIES COMPILE_DEFINITIONS
  DISTILL_PIPELINE_INSTALLED_CONFIG_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/distill_pipeline/config")

add_executable(distill_pipeline_app apps/distill_pipeline_main.cpp)
set_target_properties(distill_pipeline_app PROPERTIES OUTPUT_NAME distill_pipeline)
target_compile_options(distill_pipeline_app PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(distill_pipeline_app PRIVATE distill_pipeline)
set_target_properties(distill_pipeline PROPERTIES POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS distill_pipeline EXPORT distill_pipelineTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS distill_pipeline_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/distill_pipeline/config)
install(EXPORT distill_pipelineTargets NAMESPACE distill_pipeline:: DESTINATION share/distill_pipeline/cmake)
configure_package_config_file(cmake/distill_pipelineConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/distill_pipelineConfig.cmake
  INSTALL_DESTINATION share/distill_pipeline/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/distill_pipelineConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/distill_pipelineConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/distill_pipelineConfigVersion.cmake
  DESTINATION share/distill_pipeline/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_distill_pipeline
    test/test_bc_stage_resume.cpp
    test/test_cli.cpp
    test/test_ddpm_stage_resume.cpp
    test/test_pipeline_config.cpp
    test/test_pipeline_end_to_end.cpp
    test/test_progress.cpp
    test/test_run_directory.cpp
    test/test_sha256.cpp
    test/test_trajectory_dataset.cpp
  )
  target_compile_definitions(test_distill_pipeline PRIVATE
    DISTILL_PIPELINE_SOURCE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  target_link_libraries(test_distill_pipeline PRIVATE distill_pipeline nlohmann_json::nlohmann_json
    GTest::gtest_main GTest::gmock)
  gtest_discover_tests(test_distill_pipeline DISCOVERY_TIMEOUT 60)
endif()
