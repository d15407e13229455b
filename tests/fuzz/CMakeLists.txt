# libFuzzer targets (AFNAV_LIBFUZZER, Clang only; `make fuzz`): coverage-guided fuzzing of the C++
# entry points, with AddressSanitizer and UndefinedBehaviorSanitizer. Each is also a ctest that runs a
# fixed number of inputs from an empty corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AFNAV_LIBFUZZER needs Clang (e.g. CXX=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
endif()
set(AFNAV_FUZZ_RUNS 20000 CACHE STRING "inputs per libFuzzer ctest")
add_executable(afnav_fuzz_controller fuzz_controller.cpp)
target_link_libraries(afnav_fuzz_controller PRIVATE afnav::control)
target_compile_options(afnav_fuzz_controller PRIVATE -fsanitize=fuzzer)
target_link_options(afnav_fuzz_controller PRIVATE -fsanitize=fuzzer)
add_test(NAME libfuzzer_controller COMMAND afnav_fuzz_controller -runs=${AFNAV_FUZZ_RUNS} -max_len=65536 -seed=1)
set_tests_properties(libfuzzer_controller PROPERTIES LABELS "cpp;fuzz")
