# libFuzzer executables, one per target of fuzz_targets.h (configured only with
# -DSTORMER_FUZZ=ON and clang; scripts/fuzz.sh builds and runs them in build-fuzz/). The normal
# build compiles the same target sources into the GoogleTest replay (tests/CMakeLists.txt).
set(STORMER_FUZZ_TARGETS conf net_file checkpoint trace_episode command rcg curve_csv rcss_message)
set(fuzz_function_conf FuzzConf)
set(fuzz_function_net_file FuzzNetFile)
set(fuzz_function_checkpoint FuzzCheckpoint)
set(fuzz_function_trace_episode FuzzTraceEpisode)
set(fuzz_function_command FuzzCommand)
set(fuzz_function_rcg FuzzRcg)
set(fuzz_function_curve_csv FuzzCurveCsv)
set(fuzz_function_rcss_message FuzzRcssMessage)

foreach(target IN LISTS STORMER_FUZZ_TARGETS)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzz.cc
                                ${CMAKE_CURRENT_SOURCE_DIR}/libfuzzer_entry.cc)
  target_compile_definitions(fuzz_${target} PRIVATE STORMER_FUZZ_FUNCTION=${fuzz_function_${target}})
  target_link_libraries(fuzz_${target} PRIVATE stormer_trace stormer_rl stormer_view stormer_rcss)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()


# The seed-corpus writer (make_corpus.cc), sanitized like the targets but without libFuzzer.
add_executable(fuzz_make_corpus ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.cc)
target_link_libraries(fuzz_make_corpus PRIVATE stormer_sim stormer_rl)
set_target_properties(fuzz_make_corpus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
