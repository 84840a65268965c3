find_package(benchmark REQUIRED)

# One benchmark program per file: bench/<name>_bench.cpp -> build/bin/<name>_bench.
function(cmcl_benchmark name)
  add_executable(${name}_bench ${name}_bench.cpp)
  target_link_libraries(${name}_bench PRIVATE ${ARGN} benchmark::benchmark cmcl_warnings)
  target_compile_definitions(${name}_bench PRIVATE CMCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

cmcl_benchmark(world cmcl::world)
cmcl_benchmark(compresspp cmcl::localization)
cmcl_benchmark(sim cmcl::sim)
cmcl_benchmark(localization cmcl::sim)
cmcl_benchmark(render cmcl::render)
cmcl_benchmark(exchange cmcl::localization)
cmcl_benchmark(startup)
target_compile_definitions(startup_bench PRIVATE CMCL_BINARY="$<TARGET_FILE:cmcl>")
add_dependencies(startup_bench cmcl)
cmcl_benchmark(bag cmcl::eval)
