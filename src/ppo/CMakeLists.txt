cmake_minimum_required(VERSION 3.16)
project(ppo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(nn_core CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(ppo
  src/actor_critic.cpp
  src/bundled_envs.cpp
  src/checkpoint.cpp
  src/config.cpp
  src/env.cpp
  src/episode_recorder.cpp
  src/evaluate.cpp
  src/gae.cpp
  src/metadata_codec.cpp
  src/observation_normalizer.cpp
  src/pendulum.cpp
  src/point_reach.cpp
  src/policy.cpp
  src/ppo_loss.cpp
  src/reward_scaler.cpp
  src/rollout_buffer.cpp
  src/running_mean_std.cpp
  src/seeding.cpp
  src/thread_pool.cpp
  src/trainer.cpp
  src/training_log.cpp
  src/vector_env.cpp
)
add_library(ppo::ppo ALIAS ppo)
target_compile_options(ppo PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(ppo PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
find_package(Threads REQUIRED)
target_link_libraries(ppo PUBLIC nn_core::nn_core Threads::Threads PRIVATE yaml-cpp)
set_target_properties(ppo PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Command-line programs and the benchmark (CLI11 is header-only and used only here).
find_package(CLI11 CONFIG REQUIRED)
foreach(program ppo_train ppo_eval)
  add_executable(${program} apps/${program}.cpp)
  target_link_libraries(${program} PRIVATE ppo CLI11::CLI11)
  target_compile_options(${program} PRIVATE -Wall -Wextra -Wpedantic)
endforeach()
add_executable(ppo_bench bench/ppo_bench.cpp)
target_link_libraries(ppo_bench PRIVATE ppo CLI11::CLI11)
target_compile_options(ppo_bench PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(ppo_bench PRIVATE PPO_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ppo EXPORT ppoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ppo_train ppo_eval ppo_bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY config/ DESTINATION share/ppo/config)
install(EXPORT ppoTargets NAMESPACE ppo:: DESTINATION share/ppo/cmake)
configure_package_config_file(cmake/ppoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ppoConfig.cmake
  INSTALL_DESTINATION share/ppo/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ppoConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/ppoConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ppoConfigVersion.cmake
  DESTINATION share/ppo/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_ppo
    test/test_actor_critic.cpp
    test/test_config.cpp
    test/test_evaluate.cpp
    test/test_gae.cpp
    test/test_normalizers.cpp
    test/test_pendulum.cpp
    test/test_point_reach.cpp
    test/test_policy.cpp
    test/test_ppo_loss.cpp
    test/test_seeding.cpp
    test/test_thread_pool.cpp
    test/test_trainer.cpp
    test/test_training_log.cpp
    test/test_vector_env.cpp
  )
  target_compile_options(test_ppo PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(test_ppo PRIVATE ppo GTest::gtest_main GTest::gmock)
  target_compile_definitions(test_ppo PRIVATE PPO_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  gtest_discover_tests(test_ppo DISCOVERY_TIMEOUT 60)

  # The apps: bad input is reported as "error: ..." (exit 2); a short run trains and evaluates.
  add_test(NAME ppo_train_reports_bad_steps
    COMMAND ppo_train --env pendulum --steps -5 --out ${CMAKE_CURRENT_BINARY_DIR}/app_test_bad)
  set_tests_properties(ppo_train_reports_bad_steps PROPERTIES
    PASS_REGULAR_EXPRESSION "error: options: total_timesteps must be > 0 \\(got -5\\)")
  add_test(NAME ppo_train_then_eval_point_reach
    COMMAND sh -c "$<TARGET_FILE:ppo_train> --config ${CMAKE_CURRENT_SOURCE_DIR}/config/point_reach.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/app_test_run --quiet && $<TARGET_FILE:ppo_eval> ${CMAKE_CURRENT_BINARY_DIR}/app_test_run/checkpoint.safetensors --episodes 50")
  set_tests_properties(ppo_train_then_eval_point_reach PROPERTIES
    PASS_REGULAR_EXPRESSION "\"success_rate\":(1|0\\.9)")
endif()
