# Accuracy evaluation against the generator's labels (docs/ACCURACY.md).
add_library(shellseg_eval STATIC accuracy.cc part_source.cc)
target_include_directories(shellseg_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shellseg_eval PUBLIC shellseg_core shellseg_gen absl::strings
                      absl::str_format PRIVATE shellseg_warnings)
add_executable(shellseg-eval eval_main.cc)
target_link_libraries(shellseg-eval PRIVATE shellseg_eval absl::flags absl::flags_parse
                      absl::flags_usage shellseg_warnings)
add_executable(shellseg-debug debug_main.cc)
target_link_libraries(shellseg-debug PRIVATE shellseg_eval absl::flags absl::flags_parse
                      shellseg_warnings)
# shellseg-render: PNG of a part coloured by recognized type (judging real parts by eye).
find_package(PNG REQUIRED)
add_executable(shellseg-render render_main.cc)
target_link_libraries(shellseg-render PRIVATE shellseg_eval PNG::PNG absl::flags
                      absl::flags_parse shellseg_warnings)
