cmake_minimum_required(VERSION 3.16)
project(jaco_model VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(assimp REQUIRED)
find_package(Eigen3 3.3 NO_MODULE REQUIRED)

include(GNUInstallDirs)

# GCC 12 reports -W(maybe-)uninitialized inside its own AVX-512 intrinsics (_mm512_undefined_pd,
# GCC bug 105593, fixed in 13) wherever Eigen's vectorised code is inlined; same as nn_core.
set(JACO_MODEL_WARNINGS -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND JACO_MODEL_WARNINGS -Wno-uninitialized -Wno-maybe-uninitialized)
endif()

add_library(jaco_model
  src/asset_paths.cpp
  src/data.cpp
  src/forward_kinematics.cpp
  src/inverse_kinematics.cpp
  src/jaco.cpp
  src/jacobian.cpp
  src/kinematic_chain.cpp
  src/manipulability.cpp
  src/mesh.cpp
  src/mesh_io.cpp
  src/model.cpp
  src/parametric_mesh.cpp
  src/random_configuration.cpp
  src/sample_models.cpp
  src/urdf_loader.cpp
)
add_library(jaco_model::jaco_model ALIAS jaco_model)
# Eigen's alignment depends on the target ISA (64 bytes with AVX-512, 16 with SSE): fix it in the
# interface so a consumer built without -march=native lays out Eigen members as jaco_model does.
target_compile_definitions(jaco_model PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
target_compile_options(jaco_model PRIVATE ${JACO_MODEL_WARNINGS})
target_include_directories(jaco_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(jaco_model
  PUBLIC Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge assimp::assimp)
set_target_properties(jaco_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Installed assets first, the source tree as the fallback for builds that are not installed.
set_property(SOURCE src/asset_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  JACO_MODEL_INSTALL_ASSETS_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/jaco_model/assets"
  JACO_MODEL_SOURCE_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_executable(jaco_model_generate_meshes apps/jaco_model_generate_meshes.cpp)
target_link_libraries(jaco_model_generate_meshes PRIVATE jaco_model)
target_compile_options(jaco_model_generate_meshes PRIVATE ${JACO_MODEL_WARNINGS})

add_executable(jaco_model_bench bench/jaco_model_bench.cpp)
target_link_libraries(jaco_model_bench PRIVATE jaco_model)
target_compile_options(jaco_model_bench PRIVATE ${JACO_MODEL_WARNINGS})

include(CMakePackageConfigHelpers)
install(TARGETS jaco_model EXPORT jaco_modelTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS jaco_model_generate_meshes jaco_model_bench
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/jaco_model/assets)
install(EXPORT jaco_modelTargets NAMESPACE jaco_model:: DESTINATION share/jaco_model/cmake)
configure_package_config_file(cmake/jaco_modelConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/jaco_modelConfig.cmake
  INSTALL_DESTINATION share/jaco_model/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/jaco_modelConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/jaco_modelConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/jaco_modelConfigVersion.cmake
  DESTINATION share/jaco_model/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_jaco_model
    test/test_asset_paths.cpp
    test/test_forward_kinematics.cpp
    test/test_inverse_kinematics.cpp
    test/test_jaco.cpp
    test/test_jaco_model_generate_meshes.cpp
    test/test_jacobian.cpp
    test/test_manipulability.cpp
    test/test_mesh.cpp
    test/test_mesh_io.cpp
    test/test_parametric_mesh.cpp
    test/test_random_configuration.cpp
    test/test_urdf_loader.cpp
  )
  target_link_libraries(test_jaco_model PRIVATE jaco_model GTest::gtest_main GTest::gmock)
  target_compile_options(test_jaco_model PRIVATE ${JACO_MODEL_WARNINGS})
  target_compile_definitions(test_jaco_model PRIVATE
    JACO_MODEL_GENERATOR="$<TARGET_FILE:jaco_model_generate_meshes>")
  add_dependencies(test_jaco_model jaco_model_generate_meshes)
  gtest_discover_tests(test_jaco_model DISCOVERY_TIMEOUT 60)
endif()
