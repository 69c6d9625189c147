cmake_minimum_required(VERSION 3.16)
project(assistive_sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Bullet REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 NO_MODULE REQUIRED)
find_package(jaco_model CONFIG REQUIRED)
find_package(human_model CONFIG REQUIRED)

# GCC 12 reports -W(maybe-)uninitialized inside its own AVX-512 intrinsics (GCC bug 105593, fixed
# in 13) wherever Eigen's vectorised reductions are inlined; the same workaround as human_model.
set(ASSISTIVE_SIM_WARNINGS -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND ASSISTIVE_SIM_WARNINGS -Wno-uninitialized -Wno-maybe-uninitialized)
endif()

add_library(assistive_sim
  src/action_noise.cpp
  src/arm_manipulation_task.cpp
  src/base_placement.cpp
  src/bed_bathing_task.cpp
  src/bed_scene.cpp
  src/bed_task_episode.cpp
  src/body_description.cpp
  src/bullet_shapes.cpp
  src/bullet_world.cpp
  src/collision_queries.cpp
  src/cup.cpp
  src/drinking_task.cpp
  src/env.cpp
  src/fcl_body.cpp
  src/feeding_task.cpp
  src/human_preferences.cpp
  src/human_rig.cpp
  src/impairment.cpp
  src/multibody_instance.cpp
  src/particle_set.cpp
  src/props.cpp
  src/robot_rig.cpp
  src/scene_view.cpp
  src/scripted_controller.cpp
  src/scripted_arm_manipulation_controller.cpp
  src/scripted_bed_bathing_controller.cpp
  src/scripted_drinking_controller.cpp
  src/scripted_feeding_controller.cpp
  src/seated_person.cpp
  src/static_body.cpp
  src/task_registry.cpp
  src/tool_ik_step.cpp
  src/tracked_pairs_broadphase.cpp
  src/vector_env.cpp
)
add_library(assistive_sim::assistive_sim ALIAS assistive_sim)
target_compile_options(assistive_sim PRIVATE ${ASSISTIVE_SIM_WARNINGS})
target_include_directories(assistive_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(assistive_sim PUBLIC ${BULLET_LIBRARIES} fcl assimp::assimp urdfdom::urdfdom_model Eigen3::Eigen Threads::Threads jaco_model::jaco_model human_model::human_model)
target_include_directories(assistive_sim SYSTEM PUBLIC ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
set_target_properties(assistive_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(assistive_sim_rollout apps/rollout.cpp)
target_link_libraries(assistive_sim_rollout PRIVATE assistive_sim)
target_compile_options(assistive_sim_rollout PRIVATE ${ASSISTIVE_SIM_WARNINGS})

add_executable(assistive_sim_bench bench/bench.cpp)
target_link_libraries(assistive_sim_bench PRIVATE assistive_sim)
target_compile_options(assistive_sim_bench PRIVATE ${ASSISTIVE_SIM_WARNINGS})

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS assistive_sim_rollout assistive_sim_bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS assistive_sim EXPORT assistive_simTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT assistive_simTargets NAMESPACE assistive_sim:: DESTINATION share/assistive_sim/cmake)
configure_package_config_file(cmake/assistive_simConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/assistive_simConfig.cmake
  INSTALL_DESTINATION share/assistive_sim/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/assistive_simConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/assistive_simConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/assistive_simConfigVersion.cmake
  DESTINATION share/assistive_sim/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_assistive_sim
    test/test_action_noise.cpp
    test/test_arm_manipulation_task.cpp
    test/test_base_placement.cpp
    test/test_bed_bathing_task.cpp
    test/test_bed_scene.cpp
    test/test_body_description.cpp
    test/test_bullet_world.cpp
    test/test_collision_queries.cpp
    test/test_drinking_task.cpp
    test/test_env.cpp
    test/test_feeding_task.cpp
    test/test_impairment.cpp
    test/test_multibody_instance.cpp
    test/test_scene_view.cpp
    test/test_scripted_controller.cpp
    test/test_tracked_pairs_broadphase.cpp
    test/test_vector_env.cpp
  )
  target_link_libraries(test_assistive_sim PRIVATE assistive_sim GTest::gtest_main GTest::gmock)
  target_compile_options(test_assistive_sim PRIVATE ${ASSISTIVE_SIM_WARNINGS})
  gtest_discover_tests(test_assistive_sim DISCOVERY_TIMEOUT 60)
endif()
