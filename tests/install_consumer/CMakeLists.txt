# A program of somebody else's, built against an installed needlesteer (tests/install_test.sh):
# find_package(needlesteer) and its targets are all it needs.
cmake_minimum_required(VERSION 3.25)
project(needlesteer_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(needlesteer 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE needlesteer::needlesteer_config needlesteer::needlesteer_ipc)
