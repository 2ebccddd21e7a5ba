# heeltoe_walk_timing: the speed of the walking simulator (docs/benchmarks.md, "The walking simulator"). Part of the
# default build (with the command-line program); it only times, it tests nothing.
add_executable(heeltoe_walk_timing walk_timing.cpp)
target_link_libraries(heeltoe_walk_timing PRIVATE heeltoe heeltoe_flags)
target_compile_definitions(heeltoe_walk_timing PRIVATE HEELTOE_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
