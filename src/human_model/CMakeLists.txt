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
  src/dependency_check.cpp
)
add_library(human_model::human_model ALIAS human_model)
target_compile_options(human_model PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(human_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(human_model PUBLIC urdfdom::urdfdom_model Eigen3::Eigen)
set_target_properties(human_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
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
    test/test_dependency_check.cpp
  )
  target_link_libraries(test_human_model PRIVATE human_model GTest::gtest_main GTest::gmock)
  gtest_discover_tests(test_human_model DISCOVERY_TIMEOUT 60)
endif()
