find_package(GTest REQUIRED)
include(GoogleTest)

# The programs a test binary runs (not links) are built before it. With Ninja only its link step
# waits for them (LINK_DEPENDS on their files), so its own files compile meanwhile: on 2 cores
# that keeps both busy. The Makefile generator orders whole targets.
function(moro_test_runs test_target)
  foreach(program IN LISTS ARGN)
    if(NOT TARGET ${program})
      continue()
    elseif(CMAKE_GENERATOR MATCHES "Ninja")
      set_property(TARGET ${test_target} APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:${program}>)
    else()
      add_dependencies(${test_target} ${program})
    endif()
  endforeach()
endfunction()

# Unit tests of the library (MORO_BUILD_UNIT_TESTS; scripts/test.sh runs them in the sanitizer
# build only, see there).
if(MORO_BUILD_UNIT_TESTS)
  file(GLOB MORO_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
  add_executable(moro_unit_tests ${MORO_UNIT_TESTS})
  target_include_directories(moro_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(moro_unit_tests PRIVATE moro_cli_lib GTest::gtest GTest::gtest_main)
  target_compile_definitions(moro_unit_tests PRIVATE MORO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Orocos KDL is the independent oracle of tests/unit/test_analysis_kdl.cpp: required, so that the
  # oracle cannot vanish silently (scripts/install-deps.sh installs liborocos-kdl-dev).
  find_package(orocos_kdl REQUIRED)
  target_include_directories(moro_unit_tests PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(moro_unit_tests PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(moro_unit_tests PRIVATE MORO_HAVE_KDL=1)
  # muparser, the expression evaluator moro used before its own (src/expression.cpp), is the
  # oracle of tests/unit/test_expression_corpus.cpp: same values to the bit on a generated corpus.
  find_package(muparser REQUIRED)
  target_link_libraries(moro_unit_tests PRIVATE muparser::muparser)
  # urdfdom reads back what the URDF writer writes (tests/unit/test_robot_writer.cpp); only the
  # tests link it, never moro-cli.
  find_package(urdfdom CONFIG REQUIRED)
  target_include_directories(moro_unit_tests PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(moro_unit_tests PRIVATE ${urdfdom_LIBRARIES})
  # The picture helper's document reader (no cairo in it): the title's fixed joints are tested on
  # documents moro-cli map writes (tests/unit/test_map_merge.cpp). Outside the unity batches: its
  # file-local names would meet the tests'.
  target_sources(moro_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/picture/map_document.cpp)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/picture/map_document.cpp
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  target_include_directories(moro_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/picture)
  gtest_discover_tests(moro_unit_tests DISCOVERY_TIMEOUT 60)
  # The test files are compiled in batches (unity build): most of a test file's compile time is
  # gtest's and Eigen's templates, instantiated once per batch instead of once per file. Test
  # code is built at -O1: the code under test keeps the build type's flags.
  set_target_properties(moro_unit_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  target_compile_options(moro_unit_tests PRIVATE -O1)
  # GCC 12 warns of uninitialised values inside <regex> at -O1 with ASan (std::function in its
  # automaton states; test_robot_writer.cpp uses it) and inside Eigen's DenseStorage copy once
  # a unity batch of test files inlines it (test_velocity.cpp): known false positives, silenced
  # in the test files so that the build log shows real warnings.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(moro_unit_tests PRIVATE -Wno-maybe-uninitialized)
  endif()
  if(MORO_SANITIZE)
    # The code under test (libmoro, the front end, the helpers) has AddressSanitizer and UBSan;
    # the test files have AddressSanitizer only: UBSan's checks in gtest's and Eigen's templates
    # more than doubled their compile time (test_map.cpp: 73 s against 32 s), which CI pays on
    # every run. (Not ASan as well: Eigen's allocator depends on __SANITIZE_ADDRESS__, so every
    # file must agree on it.)
    target_compile_options(moro_unit_tests PRIVATE -fno-sanitize=undefined)
    set_source_files_properties(${PROJECT_SOURCE_DIR}/src/picture/map_document.cpp
                                PROPERTIES COMPILE_OPTIONS "-fsanitize=undefined")
  endif()
endif()

# End-to-end tests run the built moro-cli as a user would (label e2e). They run the binary
# $MORO_TEST_CLI names when set: scripts/test.sh builds them once, in the optimised build, and
# runs them there and against the sanitizer build's moro-cli (configured with
# MORO_BUILD_E2E_TESTS=OFF).
file(GLOB MORO_E2E_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp)
if(MORO_E2E_TESTS AND MORO_BUILD_E2E_TESTS)
  add_executable(moro_e2e_tests ${MORO_E2E_TESTS})
  target_include_directories(moro_e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(moro_e2e_tests PRIVATE moro nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(moro_e2e_tests PRIVATE MORO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             MORO_CLI="$<TARGET_FILE:moro-cli>")
  moro_test_runs(moro_e2e_tests moro-cli moro-cli-urdf moro-cli-map)  # helpers: beside moro-cli
  gtest_discover_tests(moro_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)
  set_target_properties(moro_e2e_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  set_source_files_properties(e2e/run_cli.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  target_compile_options(moro_e2e_tests PRIVATE -O1)
  if(MORO_SANITIZE)
    target_compile_options(moro_e2e_tests PRIVATE -fno-sanitize=undefined)  # as the unit tests
  endif()
endif()

# numpy is the independent oracle of the map and sweep tests (SVDs, quantiles), and PyYAML reads
# the robot tables there: a Python 3 with both is required, so the oracle cannot vanish silently
# (scripts/install-deps.sh installs python3-numpy and python3-yaml). Debian's /usr/bin/python3 is
# preferred over one earlier on the PATH (a pyenv or venv without them).
find_program(MORO_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MORO_PYTHON3)
  find_program(MORO_PYTHON3 NAMES python3 REQUIRED)
endif()
execute_process(COMMAND ${MORO_PYTHON3} -c "import numpy, yaml" RESULT_VARIABLE MORO_PYTHON_OK
                OUTPUT_QUIET ERROR_QUIET)
if(NOT MORO_PYTHON_OK EQUAL 0)
  message(FATAL_ERROR "${MORO_PYTHON3} lacks numpy or yaml: install python3-numpy python3-yaml "
                      "(scripts/install-deps.sh)")
endif()
if(TARGET moro_e2e_tests)
  target_compile_definitions(moro_e2e_tests PRIVATE MORO_PYTHON3="${MORO_PYTHON3}")
endif()
if(TARGET moro_unit_tests)
  moro_test_runs(moro_unit_tests moro-cli-map)  # draw_map runs it (test_picture_options.cpp)
endif()

# LAPACK (numpy) is the oracle of the singular values and rank decisions of `moro-cli rank` on
# random and near-singular configurations (6 x 6, 6 x 7 and 3 x n task Jacobians).
add_test(NAME python.check_rank_numpy
         COMMAND ${MORO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_rank_numpy.py
                 $<TARGET_FILE:moro-cli> ${PROJECT_SOURCE_DIR}/robots)
