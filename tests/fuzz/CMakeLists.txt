# libFuzzer targets (clang only): configure with -DCMAKE_CXX_COMPILER=clang++ -DMORO_BUILD_FUZZERS=ON
# (scripts/fuzz.sh does). Our libraries get coverage instrumentation; yaml-cpp and muparser are
# the system builds, exercised but not instrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MORO_BUILD_FUZZERS needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()

target_compile_options(moro PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(moro_cli_lib PRIVATE -fsanitize=fuzzer-no-link)

foreach(target fuzz_robot_file fuzz_configuration)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE moro_cli_lib)
endforeach()
