cmake_minimum_required(VERSION 3.18)
project(moro-cli VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MORO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MORO_BUILD_UNIT_TESTS "With MORO_BUILD_TESTS: also the unit tests of the library" ON)
option(MORO_BUILD_E2E_TESTS "With MORO_BUILD_TESTS: also the end-to-end tests of moro-cli" ON)
option(MORO_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(MORO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(MORO_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(MORO_BUILD_URDF "Build moro-cli-urdf, the helper that reads URDF robot files (needs urdfdom)" ON)
option(MORO_BUILD_PICTURES "Build moro-cli-map, the helper that draws map pictures (needs cairo)" ON)

if(MORO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# The kinematics library: model, forward pass, Jacobians, analysis, robot-file loader.
file(GLOB MORO_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(moro STATIC ${MORO_LIB_SOURCES})
# The library's SIMD copies (the Jacobi sweeps of the singular values, src/jacobi_lanes.hpp; the
# forward pass and the Jacobian fill, src/vec3_lanes.hpp; the sines and cosines,
# src/sincos_lanes.hpp) must round exactly as the scalar code beside them, so no file of the
# library lets the compiler fuse a multiply into an add, in any build (-march=native included).
# It is set on the whole target, precompiled header included: set on a file alone, GCC still
# fuses what it inlines from a header precompiled without it. The AVX lanes are compiled in a
# file of their own, called only where the CPU has AVX, without the precompiled Eigen header so
# that nothing of Eigen is compiled for AVX.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-ffp-contract=off MORO_HAVE_FP_CONTRACT_OFF)
if(MORO_HAVE_FP_CONTRACT_OFF)
  target_compile_options(moro PRIVATE -ffp-contract=off)
endif()
check_cxx_compiler_flag(-mavx MORO_HAVE_MAVX)
if(MORO_HAVE_MAVX)
  set_source_files_properties(src/jacobi_lanes_avx.cpp PROPERTIES
                              COMPILE_OPTIONS -mavx SKIP_PRECOMPILE_HEADERS ON)
  set_source_files_properties(src/analysis.cpp PROPERTIES COMPILE_DEFINITIONS MORO_AVX_LANES=1)
else()
  set_source_files_properties(src/jacobi_lanes_avx.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
target_include_directories(moro PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(moro::moro ALIAS moro)
# moro-cli is linked statically (MORO_STATIC_CLI): a dynamically linked moro-cli spends most of a
# one-configuration call in the dynamic loader (docs/performance.md, start-up). Debian ships
# yaml-cpp's archive next to its shared library; the build links the archive, and the installed
# package config still names yaml-cpp for library users.
option(MORO_STATIC_CLI "Link moro-cli statically (libstdc++, yaml-cpp, libc)" ON)
if(MORO_STATIC_CLI AND MORO_SANITIZE)
  set(MORO_STATIC_CLI OFF)  # the sanitizer runtimes are shared libraries
endif()
set(MORO_YAML_CPP yaml-cpp)
if(MORO_STATIC_CLI)
  find_library(MORO_YAML_CPP_ARCHIVE NAMES libyaml-cpp.a)
  if(NOT MORO_YAML_CPP_ARCHIVE)
    message(FATAL_ERROR "MORO_STATIC_CLI: libyaml-cpp.a not found (libyaml-cpp-dev ships it); "
                        "configure with -DMORO_STATIC_CLI=OFF for a dynamically linked moro-cli")
  endif()
  add_library(moro_yaml_cpp_archive STATIC IMPORTED)
  set_target_properties(moro_yaml_cpp_archive PROPERTIES
    IMPORTED_LOCATION ${MORO_YAML_CPP_ARCHIVE}
    INTERFACE_INCLUDE_DIRECTORIES "$<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>")
  set(MORO_YAML_CPP $<BUILD_INTERFACE:moro_yaml_cpp_archive> $<INSTALL_INTERFACE:yaml-cpp>)
endif()
target_link_libraries(moro PUBLIC Eigen3::Eigen Threads::Threads PRIVATE ${MORO_YAML_CPP})
target_precompile_headers(moro PRIVATE <Eigen/Dense>)

# The command-line front end, one file per subcommand.
file(GLOB MORO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
list(FILTER MORO_CLI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(moro_cli_lib STATIC ${MORO_CLI_SOURCES})
target_include_directories(moro_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(moro_cli_lib PUBLIC moro CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(moro_cli_lib PUBLIC MORO_VERSION="${PROJECT_VERSION}")
# Every front-end file parses CLI11 and nlohmann_json, a third of its compile time: parsed once
# (cmd_rank.cpp: 12.5 s -> 8.3 s of CPU at -O3).
target_precompile_headers(moro_cli_lib PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Dense>)
set_target_properties(moro_cli_lib PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
# Dragonbox (header-only) gives shortest round-trip digits faster than libstdc++'s
# std::to_chars, with the same text; without it the JSON writer uses std::to_chars.
find_package(dragonbox QUIET)
if(TARGET dragonbox::dragonbox)
  target_link_libraries(moro_cli_lib PRIVATE dragonbox::dragonbox)
  target_compile_definitions(moro_cli_lib PRIVATE MORO_HAVE_DRAGONBOX=1)
endif()

add_executable(moro-cli src/cli/main.cpp)
target_link_libraries(moro-cli PRIVATE moro_cli_lib)
if(MORO_STATIC_CLI)
  # -static-pie, not -static: a -static link leaves out the .eh_frame_hdr search table, and the
  # first exception thrown (CLI11's --help and --version, every error) then sorts the unwind
  # tables of the whole binary: 23 million instructions, several milliseconds (callgrind).
  target_compile_options(moro PRIVATE -fPIE)
  target_compile_options(moro_cli_lib PRIVATE -fPIE)
  target_compile_options(moro-cli PRIVATE -fPIE)
  target_link_options(moro-cli PRIVATE -static-pie)
endif()

# URDF input: a helper executable run by moro-cli only for a URDF robot file, so that moro-cli
# itself never links urdfdom, TinyXML or console_bridge (shared-only in Debian; moro-cli is to be
# linked statically and start fast). Built next to moro-cli, installed to libexec/moro-cli.
if(MORO_BUILD_URDF)
  find_package(urdfdom CONFIG QUIET)
  find_path(TINYXML_INCLUDE_DIR tinyxml.h)
  find_library(TINYXML_LIBRARY tinyxml)
  if(NOT urdfdom_FOUND OR NOT TINYXML_INCLUDE_DIR OR NOT TINYXML_LIBRARY)
    message(FATAL_ERROR "MORO_BUILD_URDF: urdfdom (with TinyXML and console_bridge) not found; "
                        "install liburdfdom-dev (scripts/install-deps.sh), or configure with "
                        "-DMORO_BUILD_URDF=OFF to build without URDF input")
  endif()
  file(GLOB MORO_URDF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/urdf/*.cpp)
  add_executable(moro-cli-urdf ${MORO_URDF_SOURCES})
  target_include_directories(moro-cli-urdf PRIVATE ${urdfdom_INCLUDE_DIRS} ${TINYXML_INCLUDE_DIR})
  target_link_libraries(moro-cli-urdf PRIVATE ${urdfdom_LIBRARIES} ${TINYXML_LIBRARY}
                                              Eigen3::Eigen nlohmann_json::nlohmann_json)
  install(TARGETS moro-cli-urdf RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/moro-cli)
endif()

# Map pictures: a helper executable run by moro-cli only when a .png/.svg/.pdf is asked for, so
# that moro-cli never links cairo (shared-only, with a long tail of libraries). Built next to
# moro-cli, installed to libexec/moro-cli.
if(MORO_BUILD_PICTURES)
  find_package(PkgConfig REQUIRED)
  # fontconfig: its caches are freed at exit (FcFini), which the sanitizer build's leak check needs.
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo fontconfig)
  if(NOT CAIRO_FOUND)
    message(FATAL_ERROR "MORO_BUILD_PICTURES: cairo or fontconfig not found; install libcairo2-dev "
                        "(scripts/install-deps.sh), or configure with -DMORO_BUILD_PICTURES=OFF")
  endif()
  file(GLOB MORO_PICTURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/picture/*.cpp)
  add_executable(moro-cli-map ${MORO_PICTURE_SOURCES})
  target_link_libraries(moro-cli-map PRIVATE PkgConfig::CAIRO nlohmann_json::nlohmann_json)
  install(TARGETS moro-cli-map RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/moro-cli)
endif()

include(cmake/install.cmake)

if(MORO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MORO_BUILD_BENCHMARKS)
  add_subdirectory(scripts/bench)
endif()
if(MORO_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
