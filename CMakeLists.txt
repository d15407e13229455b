cmake_minimum_required(VERSION 3.18)
# One version, one place: pyproject.toml. Plain CMake builds fall back to 0.1.0.
if(NOT DEFINED SKBUILD_PROJECT_NAME)
  set(SKBUILD_PROJECT_NAME afnav)
  set(SKBUILD_PROJECT_VERSION 0.1.0)
endif()
project(${SKBUILD_PROJECT_NAME} VERSION ${SKBUILD_PROJECT_VERSION} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(AFNAV_BUILD_SIM "Build afnav::sim (Box2D, FCL, KissFFT)" ON)
option(AFNAV_BUILD_PYTHON "Build the Python extension afnav._core" OFF)
option(AFNAV_BUILD_TESTS "Build the GoogleTest suites and register tests with ctest" ${PROJECT_IS_TOP_LEVEL})
option(AFNAV_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(AFNAV_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (make test SANITIZE=1)" OFF)
option(AFNAV_LIBFUZZER "Build the libFuzzer targets, instrumented, with ASan and UBSan (Clang only; make fuzz)" OFF)

# Sanitizers: every target of this build (the tests, and the consumer and example projects that
# tests/CMakeLists.txt builds against the installed package) is compiled and linked with them; any
# report ends the test that made it (-fno-sanitize-recover).
if(AFNAV_SANITIZE)
  set(AFNAV_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${AFNAV_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(AFNAV_LIBFUZZER)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

add_library(afnav_warnings INTERFACE)
target_compile_options(afnav_warnings INTERFACE -Wall -Wextra -Wpedantic)
# Bit-identical reruns: no fused multiply-add contraction. -fno-math-errno only drops errno
# (sqrt, lround and the like compile to single instructions with the same IEEE results).
add_library(afnav_fp INTERFACE)
target_compile_options(afnav_fp INTERFACE -ffp-contract=off -fno-math-errno)
if(AFNAV_NATIVE)
  target_compile_options(afnav_fp INTERFACE -march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(cpp/src/control)
if(AFNAV_BUILD_SIM)
  add_subdirectory(cpp/src/sim)
endif()

if(AFNAV_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()

# --- install: the C++ package for firmware (component afnav_dev) ---------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY cpp/include/afnav/control DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/afnav
        COMPONENT afnav_dev)
install(TARGETS afnav_control EXPORT afnavTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT afnav_dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT afnav_dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT afnavTargets NAMESPACE afnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/afnav
        COMPONENT afnav_dev)
configure_package_config_file(cmake/afnavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/afnavConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/afnav)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/afnavConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/afnavConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/afnavConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/afnav COMPONENT afnav_dev)

if(AFNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AFNAV_LIBFUZZER)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
