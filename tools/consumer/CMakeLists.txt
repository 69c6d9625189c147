# A project outside the workspace that depends on just nn_core and ppo through their installed
# CMake package configs: proves both are usable with find_package alone.
cmake_minimum_required(VERSION 3.16)
project(workspace_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(nn_core CONFIG REQUIRED)
find_package(ppo CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE nn_core::nn_core ppo::ppo)
