# A firmware-style program that knows afnav only through its installed CMake package and links
# nothing but afnav::control (Eigen + the standard library).
cmake_minimum_required(VERSION 3.18)
project(afnav_firmware_replay LANGUAGES CXX)
find_package(afnav REQUIRED)
add_executable(afnav_firmware_replay main.cpp energyscape_file.cpp)
target_compile_features(afnav_firmware_replay PRIVATE cxx_std_17)
target_link_libraries(afnav_firmware_replay PRIVATE afnav::control)
