# The Python package cmcl (docs/python.md): the extension module _cmcl on the project's libraries,
# the package's Python files and the media plugin beside it, in build/python/cmcl. Debian's own
# interpreter by default (its numpy and pytest are Debian's packages).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)
set(CMCL_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter of the Python tests")
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(FATAL_ERROR "${Python3_EXECUTABLE} has no numpy: install python3-numpy, or configure with -DCMCL_BUILD_PYTHON=OFF")
endif()

set(package_dir ${CMAKE_BINARY_DIR}/python/cmcl)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_cmcl NO_EXTRAS ${sources})
target_link_libraries(_cmcl PRIVATE cmcl_cli cmcl_warnings)
# Calls inside the module bind to its own functions, as in an executable: no interposition through the PLT.
target_link_options(_cmcl PRIVATE -Wl,-Bsymbolic)
set_target_properties(_cmcl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# pybind11's headers are no code of ours: their warnings stay theirs.
target_compile_options(_cmcl PRIVATE -Wno-shadow -Wno-conversion -Wno-pedantic)

file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmcl/*.py)
add_custom_command(TARGET _cmcl POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${python_files} ${package_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:cmcl_media> ${package_dir}
  COMMENT "The Python package cmcl in ${package_dir}")
add_dependencies(_cmcl cmcl_media)

# `cmake --install`: into the interpreter's own folder of packages under the prefix
# (lib/python3.X/dist-packages on Debian).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print('dist-packages' if sysconfig.get_default_scheme() == 'posix_local' else 'site-packages')"
  OUTPUT_VARIABLE packages_name OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CMCL_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${packages_name}
    CACHE PATH "Where cmake --install puts the package cmcl, under the prefix")
install(TARGETS _cmcl LIBRARY DESTINATION ${CMCL_PYTHON_INSTALL_DIR}/cmcl)
install(FILES ${python_files} DESTINATION ${CMCL_PYTHON_INSTALL_DIR}/cmcl)
install(TARGETS cmcl_media LIBRARY DESTINATION ${CMCL_PYTHON_INSTALL_DIR}/cmcl)
