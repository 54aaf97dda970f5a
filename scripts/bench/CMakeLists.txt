# Micro-benchmarks (Google Benchmark) of the forward pass and Jacobians, with Orocos KDL's solvers
# on the same chain for comparison when KDL is installed.
find_package(benchmark REQUIRED)
find_package(orocos_kdl QUIET)

add_executable(moro_bench_kinematics bench_kinematics.cpp)
target_link_libraries(moro_bench_kinematics PRIVATE moro benchmark::benchmark)
if(orocos_kdl_FOUND)
  target_include_directories(moro_bench_kinematics PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(moro_bench_kinematics PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(moro_bench_kinematics PRIVATE MORO_BENCH_KDL=1)
  message(STATUS "moro benchmarks: comparing with Orocos KDL ${orocos_kdl_VERSION}")
else()
  message(STATUS "moro benchmarks: Orocos KDL not found, KDL comparison left out")
endif()

# The rank analysis: singular values of task Jacobians (Eigen's JacobiSVD against moro's solver).
add_executable(moro_bench_analysis bench_analysis.cpp)
target_link_libraries(moro_bench_analysis PRIVATE moro benchmark::benchmark)
