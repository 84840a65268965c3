# libFuzzer programs, one per input reader (fuzz/README.md); configured with CMCL_FUZZ=ON and clang.
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)

set(cmcl_fuzzers scenario world ros_map event_log message results bag)
add_custom_target(cmcl_fuzzers)
foreach(name IN LISTS cmcl_fuzzers)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE cmcl_fuzz_targets cmcl_warnings)
  target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  add_dependencies(cmcl_fuzzers ${name}_fuzzer)
endforeach()

# Writes a real message of every method: the seeds in corpus/message/.
add_executable(write_message_seeds write_message_seeds.cpp)
target_link_libraries(write_message_seeds PRIVATE cmcl::localization cmcl_warnings)
