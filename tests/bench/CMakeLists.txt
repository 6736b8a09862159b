# Benchmarks (issue 5). Not part of ctest's default run except `bench_smoke`, a
# seconds-long run of the smallest part that keeps the binary working.
#   shellseg-bench          Google Benchmark: per-stage, Embree vs OCCT rays, end to end
#   shellseg-bench-job      one job in a fresh process, its peak memory (VmHWM)
#   shellseg-bench-service  gRPC load client: latency and throughput of shellseg-server
#   run_benchmarks.sh       runs all three and writes docs/BENCHMARKS.md
add_library(shellseg_bench_parts STATIC bench_parts.cc occt_baseline.cc)
target_include_directories(shellseg_bench_parts PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shellseg_bench_parts
  PUBLIC shellseg_core shellseg_occt absl::status absl::statusor absl::strings
  PRIVATE shellseg_warnings)
if(TARGET shellseg_gen)
  target_link_libraries(shellseg_bench_parts PRIVATE shellseg_gen)
  target_compile_definitions(shellseg_bench_parts PRIVATE SHELLSEG_BENCH_HAS_GEN=1)
endif()

add_executable(shellseg-bench shellseg_bench.cc)
target_link_libraries(shellseg-bench PRIVATE shellseg_bench_parts shellseg_core shellseg_embree
                      benchmark::benchmark shellseg_warnings)
target_compile_definitions(shellseg-bench PRIVATE SHELLSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(shellseg-bench-job job_memory.cc)
target_link_libraries(shellseg-bench-job PRIVATE shellseg_core shellseg_warnings)

if(TARGET shellseg_proto)
  add_executable(shellseg-bench-service service_bench.cc)
  target_link_libraries(shellseg-bench-service PRIVATE shellseg_proto gRPC::grpc++
                        absl::flags absl::flags_parse absl::strings absl::time shellseg_warnings)
endif()

add_test(NAME bench_smoke
         COMMAND shellseg-bench --sets=grid --grid_faces=50 --max_rays=50
                 --benchmark_min_time=0.01 "--benchmark_filter=^(Stages|Rays|EndToEnd)/grid/50$")
set_tests_properties(bench_smoke PROPERTIES LABELS "bench;smoke" TIMEOUT 120)

# Quick per-stage after-load timing of a few parts (profiling aid; see after_load.cc).
add_executable(shellseg-bench-after-load after_load.cc)
target_link_libraries(shellseg-bench-after-load PRIVATE shellseg_bench_parts shellseg_core
                      shellseg_warnings)

# The benchmarks run with the server's malloc (tcmalloc when found, see
# server/CMakeLists.txt), so that their figures are those of a worker's job.
find_library(SHELLSEG_TCMALLOC_LIB tcmalloc_minimal)
if(SHELLSEG_TCMALLOC_LIB)
  foreach(_bench shellseg-bench shellseg-bench-job shellseg-bench-after-load)
    target_link_libraries(${_bench} PRIVATE ${SHELLSEG_TCMALLOC_LIB})
  endforeach()
endif()
