find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per area folder; new test files are picked up without editing this file.
function(afnav_area_tests area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(afnav_${area}_tests ${sources})
  target_link_libraries(afnav_${area}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main afnav_warnings)
  target_compile_definitions(afnav_${area}_tests PRIVATE
    AFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AFNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/python/afnav/data")
  gtest_discover_tests(afnav_${area}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpp)
endfunction()

afnav_area_tests(control afnav::control afnav_control_internal)
if(AFNAV_BUILD_SIM)
  afnav_area_tests(sim afnav::sim afnav_control_internal)
endif()

# A separate C++ project that links the installed afnav::control through find_package(afnav).
set(consumer_prefix ${CMAKE_CURRENT_BINARY_DIR}/consumer-prefix)
add_test(NAME install_afnav_control
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${consumer_prefix}
                 --component afnav_dev)
# With AFNAV_SANITIZE the installed library is instrumented: its users compile and link the same way.
set(consumer_flags)
if(AFNAV_SANITIZE)
  string(JOIN " " sanitize_flags ${AFNAV_SANITIZE_FLAGS})
  set(consumer_flags "-DCMAKE_CXX_FLAGS=${sanitize_flags}"
      "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined,float-cast-overflow")
endif()
add_test(NAME consumer_configure
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${CMAKE_CURRENT_BINARY_DIR}/consumer-build
                 -DCMAKE_PREFIX_PATH=${consumer_prefix} -DCMAKE_BUILD_TYPE=Release ${consumer_flags})
add_test(NAME consumer_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_CURRENT_BINARY_DIR}/consumer-build)
add_test(NAME consumer_run COMMAND ${CMAKE_CURRENT_BINARY_DIR}/consumer-build/afnav_consumer)
# A fresh prefix each run, so that a header no longer installed cannot linger from an earlier one.
add_test(NAME consumer_prefix_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${consumer_prefix})
set_tests_properties(consumer_prefix_clean PROPERTIES FIXTURES_SETUP consumer_prefix_clean LABELS cpp)
set_tests_properties(install_afnav_control PROPERTIES FIXTURES_REQUIRED consumer_prefix_clean
                     FIXTURES_SETUP afnav_installed LABELS cpp)
add_test(NAME installed_headers_public_only
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${consumer_prefix} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_installed_headers.cmake)
set_tests_properties(installed_headers_public_only PROPERTIES FIXTURES_REQUIRED afnav_installed LABELS cpp
                     PASS_REGULAR_EXPRESSION "afnav installed headers ok")
set_tests_properties(consumer_configure PROPERTIES FIXTURES_REQUIRED afnav_installed FIXTURES_SETUP consumer_configured LABELS cpp)
set_tests_properties(consumer_build PROPERTIES FIXTURES_REQUIRED consumer_configured FIXTURES_SETUP consumer_built LABELS cpp)
set_tests_properties(consumer_run PROPERTIES FIXTURES_REQUIRED consumer_built LABELS cpp
                     PASS_REGULAR_EXPRESSION "afnav consumer ok")

# The Python suite, against the _core built here.
if(AFNAV_BUILD_PYTHON)
  add_test(NAME pytest COMMAND ${Python_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/python -q
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(pytest PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;AFNAV_CORE_DIR=${PROJECT_BINARY_DIR}/afnav_core")
endif()

# Example programs (examples/*/), built against the installed package like the consumer above.
include(${PROJECT_SOURCE_DIR}/examples/tests.cmake OPTIONAL)
