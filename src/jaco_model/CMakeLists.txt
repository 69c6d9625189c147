cmake_minimum_required(VERSION 3.16)
project(jaco_model VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(Eigen3 3.3 NO_MODULE REQUIRED)

add_library(jaco_model
  src/dependency_check.cpp
)
add_library(jaco_model::jaco_model ALIAS jaco_model)
target_compile_options(jaco_model PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(jaco_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(jaco_model PUBLIC urdfdom::urdfdom_model assimp::assimp Eigen3::Eigen)
set_target_properties(jaco_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS jaco_model EXPORT jaco_modelTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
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
    test/test_dependency_check.cpp
  )
  target_link_libraries(test_jaco_model PRIVATE jaco_model GTest::gtest_main GTest::gmock)
  gtest_discover_tests(test_jaco_model DISCOVERY_TIMEOUT 60)
endif()
