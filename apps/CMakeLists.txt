# The commands as a library, for the executable and the Python module (python/); main.cpp alone
# makes the executable.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(cmcl_cli STATIC ${sources})
target_include_directories(cmcl_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(cmcl_cli PUBLIC cmcl::world cmcl::scenarios cmcl::sim cmcl::eval cmcl::report cmcl::render cmcl::viz
                      nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE cmcl_warnings)
target_compile_definitions(cmcl_cli PRIVATE CMCL_PAPER_SUITE_DIR="${PROJECT_SOURCE_DIR}/scenarios/suites/paper")
add_dependencies(cmcl_cli cmcl_revision)

add_executable(cmcl main.cpp)
target_link_libraries(cmcl PRIVATE cmcl_cli cmcl_warnings)
install(TARGETS cmcl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
