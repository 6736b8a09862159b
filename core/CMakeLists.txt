# shellseg_core: STEP loading, the B-rep model layer, the ray caster and the
# recognition stages. No gRPC in here.
file(GLOB SHELLSEG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(shellseg_core STATIC ${SHELLSEG_CORE_SOURCES})
target_include_directories(shellseg_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(shellseg_core PUBLIC SHELLSEG_VERSION="${PROJECT_VERSION}")
target_link_libraries(shellseg_core
  PUBLIC shellseg_occt absl::status absl::statusor absl::strings absl::span absl::time
         absl::synchronization
  PRIVATE shellseg_warnings shellseg_embree spdlog::spdlog Threads::Threads)
