# A project outside the workspace that depends on installed packages through their CMake package
# configs alone: nn_core and ppo (consumer), and distill_pipeline with everything below it
# (consumer_pipeline).
cmake_minimum_required(VERSION 3.16)
project(workspace_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(nn_core CONFIG REQUIRED)
find_package(ppo CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE nn_core::nn_core ppo::ppo)
find_package(distill_pipeline CONFIG REQUIRED)
add_executable(consumer_pipeline pipeline_main.cpp)
target_link_libraries(consumer_pipeline PRIVATE distill_pipeline::distill_pipeline)
