# A firmware-style program that knows afnav only through its installed CMake package.
cmake_minimum_required(VERSION 3.18)
project(afnav_consumer LANGUAGES CXX)
find_package(afnav REQUIRED)
add_executable(afnav_consumer main.cpp)
target_link_libraries(afnav_consumer PRIVATE afnav::control)
