cmake_minimum_required(VERSION 3.16)
project(human_model VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(urdfdom REQUIRED)
find_package(Eigen3 3.3 NO_MODULE REQUIRED)

add_library(human_model
  src/bathing_targets.cpp
  src/body.cpp
  src/body_params.cpp
  src/export_files.cpp
  src/impairment.cpp
  src/joint_limits.cpp
  src/kinematics.cpp
  src/pose.cpp
  src/self_collision.cpp
  src/shape_inertia.cpp
  src/urdf_export.cpp
)
add_library(human_model::human_model ALIAS human_model)
# Eigen's alignment depends on the target ISA (64 bytes with AVX-512, 16 with SSE): fix it in the
# interface so a consumer built without -march=native lays out Eigen members as human_model does.
target_compile_definitions(human_model PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
# GCC 12 reports -W(maybe-)uninitialized inside its own AVX-512 intrinsics (_mm512_undefined_pd,
# GCC bug 105593, fixed in 13) wherever Eigen's vectorised reductions are inlined.
set(HUMAN_MODEL_WARNINGS -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND HUMAN_MODEL_WARNINGS -Wno-uninitialized -Wno-maybe-uninitialized)
endif()
target_compile_options(human_model PRIVATE ${HUMAN_MODEL_WARNINGS})
target_include_directories(human_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(human_model PUBLIC urdfdom::urdfdom_model Eigen3::Eigen)
set_target_properties(human_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(CLI11 CONFIG REQUIRED)
add_executable(human_model_export apps/human_model_export.cpp)
target_compile_options(human_model_export PRIVATE ${HUMAN_MODEL_WARNINGS})
target_link_libraries(human_model_export PRIVATE human_model CLI11::CLI11)

add_executable(bench_human_model bench/bench_human_model.cpp)
target_compile_options(bench_human_model PRIVATE ${HUMAN_MODEL_WARNINGS})
target_link_libraries(bench_human_model PRIVATE human_model)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS human_model_export RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS human_model EXPORT human_modelTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT human_modelTargets NAMESPACE human_model:: DESTINATION share/human_model/cmake)
configure_package_config_file(cmake/human_modelConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/human_modelConfig.cmake
  INSTALL_DESTINATION share/human_model/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/human_modelConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/human_modelConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/human_modelConfigVersion.cmake
  DESTINATION share/human_model/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_human_model
    test/test_bathing_targets.cpp
    test/test_body.cpp
    test/test_body_params.cpp
    test/test_export_files.cpp
    test/test_impairment.cpp
    test/test_joint_limits.cpp
    test/test_kinematics.cpp
    test/test_pose.cpp
    test/test_self_collision.cpp
    test/test_shape_inertia.cpp
    test/test_urdf_export.cpp
  )
  target_compile_options(test_human_model PRIVATE ${HUMAN_MODEL_WARNINGS})
  target_link_libraries(test_human_model PRIVATE human_model urdfdom::urdfdom_model
    GTest::gtest_main GTest::gmock)
  target_compile_definitions(test_human_model PRIVATE
    HUMAN_MODEL_EXPORT_EXE="$<TARGET_FILE:human_model_export>")
  gtest_discover_tests(test_human_model DISCOVERY_TIMEOUT 60)
endif()
