# shellseg-server and its worker mode. Everything but main() is in
# shellseg_server_lib so the throughput benchmark links the same code.
add_library(shellseg_worker_ipc STATIC worker_ipc.proto)
protobuf_generate(TARGET shellseg_worker_ipc LANGUAGE cpp
                  IMPORT_DIRS ${PROJECT_SOURCE_DIR}/proto
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(shellseg_worker_ipc PUBLIC ${PROJECT_BINARY_DIR})
target_link_libraries(shellseg_worker_ipc PUBLIC shellseg_proto protobuf::libprotobuf)

find_package(prometheus-cpp CONFIG REQUIRED)

add_library(shellseg_server_lib STATIC
  flags.cc frame_io.cc logging.cc metrics.cc service.cc worker.cc worker_pool.cc)
target_include_directories(shellseg_server_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shellseg_server_lib
  PUBLIC shellseg_worker_ipc shellseg_proto shellseg_core gRPC::grpc++
         prometheus-cpp::core prometheus-cpp::pull spdlog::spdlog nlohmann_json::nlohmann_json
         absl::flags absl::flags_parse absl::flags_reflection absl::flags_usage absl::time
         absl::strings absl::status absl::statusor Threads::Threads
  PRIVATE shellseg_warnings)

add_executable(shellseg-server main.cc)
target_link_libraries(shellseg-server PRIVATE shellseg_server_lib gRPC::grpc++_reflection
                      shellseg_warnings)
# tcmalloc (gperftools, Debian libgoogle-perftools-dev) as malloc of the server and its
# workers (the same binary): OCCT's STEP reader and mesher allocate and free millions of
# small blocks per job, and with tcmalloc a job takes ~8 % fewer instructions and ~12 %
# less time than with glibc's malloc, with identical results (docs/BENCHMARKS.md, issue 5).
# No code calls it: it replaces malloc by being a dependency of the executable (the
# linker keeps it, as it does not link --as-needed by default; readelf -d shows it as
# NEEDED). Without the library the server builds with glibc's malloc.
find_library(SHELLSEG_TCMALLOC_LIB tcmalloc_minimal)
if(SHELLSEG_TCMALLOC_LIB)
  target_link_libraries(shellseg-server PRIVATE ${SHELLSEG_TCMALLOC_LIB})
endif()
install(TARGETS shellseg-server RUNTIME DESTINATION bin)

# Throughput of the worker-process pool against threads in one process.
add_executable(shellseg-throughput-bench throughput_bench.cc)
target_link_libraries(shellseg-throughput-bench PRIVATE shellseg_server_lib shellseg_warnings)
if(SHELLSEG_TCMALLOC_LIB)
  target_link_libraries(shellseg-throughput-bench PRIVATE ${SHELLSEG_TCMALLOC_LIB})
endif()
