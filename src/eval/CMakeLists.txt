cmake_minimum_required(VERSION 3.16)
project(eval VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(assistive_sim CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # Debian libosmesa6-dev

add_library(eval
  src/atomic_file.cpp
  src/bootstrap_interval.cpp
  src/episode_metrics.cpp
  src/episode_recording.cpp
  src/episodes_csv.cpp
  src/evaluation.cpp
  src/evaluation_comparison.cpp
  src/image.cpp
  src/mcnemar_test.cpp
  src/parallel_for.cpp
  src/policy_summary.cpp
  src/recording_renderer.cpp
  src/renderer.cpp
  src/report.cpp
  src/sim_environment.cpp
  src/svg_plot.cpp
  src/wilson_interval.cpp
)
add_library(eval::eval ALIAS eval)
target_compile_options(eval PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(eval PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(eval PUBLIC assistive_sim::assistive_sim Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG PkgConfig::OSMESA)
set_target_properties(eval PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(eval_render apps/render.cpp)
target_link_libraries(eval_render PRIVATE eval nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(eval_render PRIVATE -Wall -Wextra -Wpedantic)

add_executable(eval_bench_render bench/bench_render.cpp)
target_link_libraries(eval_bench_render PRIVATE eval)
target_compile_options(eval_bench_render PRIVATE -Wall -Wextra -Wpedantic)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS eval_render eval_bench_render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS eval EXPORT evalTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT evalTargets NAMESPACE eval:: DESTINATION share/eval/cmake)
configure_package_config_file(cmake/evalConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/evalConfig.cmake
  INSTALL_DESTINATION share/eval/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/evalConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/evalConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/evalConfigVersion.cmake
  DESTINATION share/eval/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_eval
    test/test_atomic_file.cpp
    test/test_bootstrap_interval.cpp
    test/test_episode_metrics.cpp
    test/test_episode_recording.cpp
    test/test_episodes_csv.cpp
    test/test_evaluation.cpp
    test/test_evaluation_comparison.cpp
    test/test_image.cpp
    test/test_mcnemar_test.cpp
    test/test_parallel_for.cpp
    test/test_render_app.cpp
    test/test_renderer.cpp
    test/test_report.cpp
    test/test_sim_environment.cpp
    test/test_svg_plot.cpp
    test/test_wilson_interval.cpp
  )
  target_link_libraries(test_eval PRIVATE eval nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
  target_compile_definitions(test_eval PRIVATE EVAL_RENDER_APP="$<TARGET_FILE:eval_render>")
  add_dependencies(test_eval eval_render)
  gtest_discover_tests(test_eval DISCOVERY_TIMEOUT 60)
endif()
