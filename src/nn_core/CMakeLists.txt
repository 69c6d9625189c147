cmake_minimum_required(VERSION 3.16)
project(nn_core VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 NO_MODULE REQUIRED)

add_library(nn_core
  src/dependency_check.cpp
)
add_library(nn_core::nn_core ALIAS nn_core)
target_compile_options(nn_core PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(nn_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nn_core PUBLIC Eigen3::Eigen)
set_target_properties(nn_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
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
    test/test_dependency_check.cpp
  )
  target_link_libraries(test_nn_core PRIVATE nn_core GTest::gtest_main GTest::gmock)
  gtest_discover_tests(test_nn_core DISCOVERY_TIMEOUT 60)
endif()
