cmake_minimum_required(VERSION 3.16)
project(nn_core VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 NO_MODULE REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(nn_core
  src/activations.cpp
  src/adam.cpp
  src/arithmetic.cpp
  src/attention.cpp
  src/autograd.cpp
  src/buffer.cpp
  src/clip_grad.cpp
  src/distributions.cpp
  src/dropout.cpp
  src/elementwise.cpp
  src/embedding.cpp
  src/ema.cpp
  src/gemm_config.cpp
  src/generator.cpp
  src/init.cpp
  src/layer_norm.cpp
  src/linear.cpp
  src/loss.cpp
  src/lr_schedule.cpp
  src/matmul.cpp
  src/module.cpp
  src/multihead_attention.cpp
  src/optimizer.cpp
  src/panel_gemm.cpp
  src/reduction.cpp
  src/safetensors.cpp
  src/sequential.cpp
  src/sgd.cpp
  src/shape.cpp
  src/small_gemv.cpp
  src/softmax.cpp
  src/shape_ops.cpp
  src/tensor.cpp
  src/threads.cpp
  src/transformer.cpp
)
add_library(nn_core::nn_core ALIAS nn_core)
# Eigen's alignment depends on the target ISA (64 bytes with AVX-512, 16 with SSE): fix it in the
# interface so a consumer built without -march=native lays out Eigen members as nn_core does.
target_compile_definitions(nn_core PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
target_compile_options(nn_core PRIVATE -Wall -Wextra -Wpedantic)
# GCC 12 reports -W(maybe-)uninitialized inside its own AVX-512 intrinsics (_mm512_undefined_ps,
# GCC bug 105593, fixed in 13) wherever Eigen's vectorised exp/erf/rsqrt are inlined.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(nn_core PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
endif()
target_include_directories(nn_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nn_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(nn_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(nn_core_bench bench/nn_core_bench.cpp)
target_compile_options(nn_core_bench PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(nn_core_bench PRIVATE nn_core)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS nn_core_bench RUNTIME DESTINATION lib/${PROJECT_NAME})
install(TARGETS nn_core EXPORT nn_coreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT nn_coreTargets NAMESPACE nn_core:: DESTINATION share/nn_core/cmake)
configure_package_config_file(cmake/nn_coreConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/nn_coreConfig.cmake
  INSTALL_DESTINATION share/nn_core/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nn_coreConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/nn_coreConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/nn_coreConfigVersion.cmake
  DESTINATION share/nn_core/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_nn_core
    test/gradcheck.cpp
    test/test_arithmetic.cpp
    test/test_attention.cpp
    test/test_autograd.cpp
    test/test_clip_grad.cpp
    test/test_distributions.cpp
    test/test_dropout.cpp
    test/test_elementwise.cpp
    test/test_embedding.cpp
    test/test_ema.cpp
    test/test_generator.cpp
    test/test_init.cpp
    test/test_layer_norm.cpp
    test/test_learning.cpp
    test/test_lr_schedule.cpp
    test/test_matmul.cpp
    test/test_module.cpp
    test/test_optimizer.cpp
    test/test_reduction.cpp
    test/test_safetensors.cpp
    test/test_shape.cpp
    test/test_shape_ops.cpp
    test/test_softmax.cpp
    test/test_threads.cpp
    test/test_transformer.cpp
  )
  target_compile_options(test_nn_core PRIVATE -Wall -Wextra -Wpedantic)
  target_compile_definitions(test_nn_core PRIVATE
    NN_CORE_TEST_PYTHON="/usr/bin/python3")
  target_link_libraries(test_nn_core PRIVATE nn_core GTest::gtest_main GTest::gmock)
  gtest_discover_tests(test_nn_core DISCOVERY_TIMEOUT 60)
endif()
