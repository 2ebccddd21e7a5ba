# libFuzzer targets (clang only; tools/fuzz.sh builds them in their own folder and runs each for a bounded time).
# The library is compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt), each target
# links -fsanitize=fuzzer,address,undefined.
foreach(target urdf key_value scenario dh csv_columns csv_table)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE heeltoe heeltoe_flags)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The command line: the subcommands' sources, without main.
add_executable(fuzz_cli fuzz_cli.cpp ${PROJECT_SOURCE_DIR}/apps/options.cpp ${PROJECT_SOURCE_DIR}/apps/cmd_demo.cpp
  ${PROJECT_SOURCE_DIR}/apps/cmd_gait.cpp ${PROJECT_SOURCE_DIR}/apps/cmd_pd.cpp ${PROJECT_SOURCE_DIR}/apps/cmd_walk.cpp)
target_link_libraries(fuzz_cli PRIVATE heeltoe heeltoe_flags)
target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_cli PRIVATE HEELTOE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
