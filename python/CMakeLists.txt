# The metavol Python module (pybind11) for Debian's Python, the one Blender uses too (docs/python.md).
file(GLOB METAVOL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation, whose serial link costs minutes and buys nothing in a thin binding.
pybind11_add_module(metavol_python MODULE NO_EXTRAS ${METAVOL_PYTHON_SOURCES})
set_target_properties(metavol_python PROPERTIES OUTPUT_NAME metavol LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(metavol_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metavol_python PRIVATE metavol_core metavol_warnings)
target_compile_definitions(metavol_python PRIVATE METAVOL_VERSION="${PROJECT_VERSION}")
if(TARGET metavol_mesh)
  target_link_libraries(metavol_python PRIVATE metavol_mesh)
  target_compile_definitions(metavol_python PRIVATE METAVOL_WITH_MESH=1)
endif()

# Where Debian's Python looks: PREFIX/lib/python3/dist-packages for the system's own packages (/usr, so the
# .deb), PREFIX/lib/python3.X/dist-packages for a local install (/usr/local). The prefix is only known at
# install time (cpack stages under a folder of its own ending in /usr), so the choice is made then.
set(METAVOL_PYTHON_VERSION "${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}")
install(CODE "
  if(CMAKE_INSTALL_PREFIX MATCHES \"(^|/)usr/?$\")
    set(metavol_python_dir \"\${CMAKE_INSTALL_PREFIX}/lib/python3/dist-packages\")
  else()
    set(metavol_python_dir \"\${CMAKE_INSTALL_PREFIX}/lib/python${METAVOL_PYTHON_VERSION}/dist-packages\")
  endif()
  file(INSTALL \"$<TARGET_FILE:metavol_python>\" DESTINATION \"\${metavol_python_dir}\")
")
