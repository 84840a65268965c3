cmake_minimum_required(VERSION 3.22)
project(cmcl VERSION 0.1.0 LANGUAGES C CXX)

# Release by default, but only when the user names no build type.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(CMCL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CMCL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CMCL_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
option(CMCL_FUZZ "Build the libFuzzer targets in fuzz/; needs clang (scripts/fuzz.sh)" OFF)
option(CMCL_BUILD_PYTHON "Build the Python module cmcl (python/, docs/python.md); needs pybind11 and numpy" ON)
include(GNUInstallDirs)

# The Python module links the project's static libraries into a shared object: they are compiled
# position-independent then, without semantic interposition, so that calls inside a library stay
# direct and inlinable as in an executable (docs/benchmarks.md, "Position-independent code").
if(CMCL_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# Sanitizers (fuzz/README.md): any report aborts, so a test or a fuzzer sees it as a failure.
if(CMCL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CMCL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CMCL_FUZZ needs clang, e.g. CC=clang-14 CXX=clang++-14")
  endif()
  # The libraries get the coverage hooks; fuzz/ links the libFuzzer driver into its targets only.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings on for the project's own targets. No -ffast-math: results must be reproducible.
add_library(cmcl_warnings INTERFACE)
target_compile_options(cmcl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -ffp-contract=off)
# GCC 12 false positives inside Eigen's SSE code and std::string concatenation (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(cmcl_warnings INTERFACE -Wno-maybe-uninitialized -Wno-restrict)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)

# Source revision, recorded in results: regenerated at every build (scripts/revision.cmake).
add_custom_target(cmcl_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/cmcl_revision.hpp
          -P ${CMAKE_SOURCE_DIR}/scripts/revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/cmcl_revision.hpp)

# cmcl_module(NAME DEPS...): one library per top-level folder, sources in NAME/src,
# public headers in NAME/include/cmcl/NAME, alias cmcl::NAME.
function(cmcl_module name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp)
  add_library(cmcl_${name} STATIC ${sources})
  add_library(cmcl::${name} ALIAS cmcl_${name})
  target_include_directories(cmcl_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name}/include)
  target_link_libraries(cmcl_${name} PUBLIC ${ARGN} PRIVATE cmcl_warnings)
endfunction()

# The base layer (docs/architecture.md): poses, seeded streams, grid geometry, input errors,
# checked output files, the media plugin's loader and image codecs.
cmcl_module(core Eigen3::Eigen ${CMAKE_DL_LIBS})
cmcl_module(localization cmcl::core Eigen3::Eigen)
cmcl_module(world cmcl::core Eigen3::Eigen box2d::box2d yaml-cpp)
target_compile_definitions(cmcl_world PRIVATE CMCL_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/world/maps")
cmcl_module(robots cmcl::world cmcl::localization box2d::box2d)
cmcl_module(scenarios cmcl::world cmcl::robots yaml-cpp)
cmcl_module(sim cmcl::world cmcl::robots cmcl::scenarios cmcl::localization box2d::box2d)
# ROS 2 bags (docs/ros.md): CDR, MCAP with zstd chunks, rosbag2 folders of MCAP or sqlite3 files.
find_package(ZLIB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
cmcl_module(ros cmcl::core ZLIB::ZLIB SQLite::SQLite3 PkgConfig::ZSTD yaml-cpp)
cmcl_module(eval cmcl::localization cmcl::sim cmcl::ros nlohmann_json::nlohmann_json)
# The media plugin (render/include/cmcl/render/media.hpp): OSMesa, image codecs and video encoders,
# loaded at first use from the executables' folder, so that nothing else loads them.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(cmcl_media MODULE render/plugin/gl_context.cpp render/plugin/media_plugin.cpp render/src/scene.cpp)
target_include_directories(cmcl_media PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render/include ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(cmcl_media PRIVATE PkgConfig::OSMESA opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio cmcl_warnings)
set_target_properties(cmcl_media PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin CXX_VISIBILITY_PRESET hidden
                                            VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS cmcl_media LIBRARY DESTINATION ${CMAKE_INSTALL_BINDIR})
cmcl_module(render cmcl::core opencv_core opencv_imgproc)
add_dependencies(cmcl_render cmcl_media)
cmcl_module(viz cmcl::render cmcl::sim cmcl::localization)
# The report: tables and figures drawn from results (report/data/published.yaml compiled in).
cmcl_module(report cmcl::eval cmcl::render opencv_core opencv_imgproc)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report/data/published.yaml PUBLISHED_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/data/published.yaml)
configure_file(report/src/published_data.cpp.in ${CMAKE_BINARY_DIR}/generated/published_data.cpp @ONLY)
target_sources(cmcl_report PRIVATE ${CMAKE_BINARY_DIR}/generated/published_data.cpp)

add_subdirectory(apps)
if(CMCL_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(CMCL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CMCL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CMCL_FUZZ)
  add_subdirectory(fuzz)
endif()
