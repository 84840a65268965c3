find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per module: tests/<module>/*_test.cpp.
function(cmcl_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main cmcl_warnings)
  target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${module}_tests PRIVATE
    CMCL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    CMCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CMCL_BINARY="$<TARGET_FILE:cmcl>")
  if(module STREQUAL "apps")
    add_dependencies(${module}_tests cmcl)
  endif()
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${module})
endfunction()

cmcl_module_tests(core cmcl::core)
cmcl_module_tests(localization cmcl::localization)
# Tests read back images and videos with OpenCV itself; the project's code loads its codecs
# through the media plugin only (cmcl/render/media.hpp).
cmcl_module_tests(world cmcl::world opencv_imgcodecs)
cmcl_module_tests(robots cmcl::robots)
cmcl_module_tests(scenarios cmcl::scenarios)
cmcl_module_tests(sim cmcl::sim)
cmcl_module_tests(ros cmcl::ros SQLite::SQLite3)
cmcl_module_tests(eval cmcl::eval SQLite::SQLite3)
cmcl_module_tests(report cmcl::report)
cmcl_module_tests(render cmcl::render opencv_imgcodecs opencv_videoio)
cmcl_module_tests(viz cmcl::viz cmcl::eval opencv_imgcodecs)
cmcl_module_tests(apps cmcl::world cmcl::scenarios opencv_imgcodecs opencv_videoio nlohmann_json::nlohmann_json)
# The fuzz targets' entry points on their seeds and findings (fuzz/README.md).
include(${PROJECT_SOURCE_DIR}/fuzz/targets.cmake)
cmcl_module_tests(fuzz cmcl_fuzz_targets)
# The golden results: event logs and results of two bundled scenarios, to the bit (tests/golden/check.sh).
add_test(NAME golden COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check.sh $<TARGET_FILE:cmcl> ${CMAKE_CURRENT_BINARY_DIR}/golden)
set_tests_properties(golden PROPERTIES LABELS apps TIMEOUT 600)
# Bags of unseen runs read with the MCAP project's own reader (tests/ros/reader_test.sh, docs/ros.md).
add_test(NAME bag_reader COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros/reader_test.sh $<TARGET_FILE:cmcl> ${CMAKE_CURRENT_BINARY_DIR}/bag_reader)
set_tests_properties(bag_reader PROPERTIES LABELS apps TIMEOUT 600)
# The Python package against the executable, and installed (tests/python/run.sh, docs/python.md).
if(CMCL_BUILD_PYTHON)
  add_test(NAME python COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/run.sh ${CMCL_PYTHON} ${CMAKE_BINARY_DIR}/python $<TARGET_FILE:cmcl>)
  set_tests_properties(python PROPERTIES LABELS apps TIMEOUT 900)
endif()
# The layers of docs/architecture.md, include by include (scripts/check-layers.sh).
add_test(NAME layers COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh)
set_tests_properties(layers PROPERTIES LABELS apps)
