# The fuzz targets' entry points (fuzz/targets/): one library for the libFuzzer programs in fuzz/
# and for the regression test in tests/fuzz/, whichever includes this file first.
include_guard(GLOBAL)
file(GLOB cmcl_fuzz_target_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/targets/*.cpp)
add_library(cmcl_fuzz_targets STATIC ${cmcl_fuzz_target_sources})
target_include_directories(cmcl_fuzz_targets PUBLIC ${CMAKE_CURRENT_LIST_DIR}/targets)
target_link_libraries(cmcl_fuzz_targets PUBLIC cmcl::scenarios cmcl::sim cmcl::eval cmcl::world cmcl::localization PRIVATE cmcl_warnings)
target_compile_definitions(cmcl_fuzz_targets PRIVATE CMCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
