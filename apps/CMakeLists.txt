file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cmcl ${sources})
target_link_libraries(cmcl PRIVATE cmcl::world cmcl::scenarios cmcl::sim cmcl::eval cmcl::render cmcl_warnings)
target_compile_definitions(cmcl PRIVATE CMCL_REVISION="${CMCL_REVISION}"
                           CMCL_PAPER_SUITE_DIR="${PROJECT_SOURCE_DIR}/scenarios/suites/paper")
