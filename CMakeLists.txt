cmake_minimum_required(VERSION 3.20)
# C is enabled because Debian's VTK 9.1 config looks for MPI, which needs it.
project(MetaVol VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(METAVOL_GUI "Build the Qt/VTK window (metavol gui, metavol render); needs METAVOL_MESH" ON)
option(METAVOL_MESH "Build the VTK/CGAL mesh module (metavol mesh); needs no Qt" ON)
if(METAVOL_GUI AND NOT METAVOL_MESH)
  message(FATAL_ERROR "METAVOL_GUI needs METAVOL_MESH: the window draws isosurfaces and checks them with CGAL. "
                      "Configure with -DMETAVOL_GUI=OFF for a build without VTK and CGAL.")
endif()
option(METAVOL_TESTS "Build the tests and benchmarks" ON)
# The Python module is built for Debian's own Python (the one Blender uses), not for one that comes first on
# PATH (pyenv, a virtualenv), unless Python_EXECUTABLE says otherwise.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
option(METAVOL_PYTHON "Build the metavol Python module (pybind11, NumPy)" ${pybind11_FOUND})
option(METAVOL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(METAVOL_FUZZ "Build the libFuzzer target (needs clang)" OFF)
option(METAVOL_STRICT_WARNINGS "Treat warnings as errors" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_library(metavol_warnings INTERFACE)
target_compile_options(metavol_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
# GCC 12 warns -Wrestrict inside libstdc++'s own std::string concatenation (GCC bug 105329), not our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(metavol_warnings INTERFACE -Wno-restrict)
endif()
if(METAVOL_STRICT_WARNINGS)
  target_compile_options(metavol_warnings INTERFACE -Werror)
endif()

if(METAVOL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(METAVOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "METAVOL_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  # Coverage for libFuzzer in everything; the sanitizers turn silent corruption into a reported crash.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(TBB REQUIRED)
find_package(Boost REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(core)
if(METAVOL_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(METAVOL_PYTHON)
  add_subdirectory(python)
endif()
if(METAVOL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(METAVOL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Install like a desktop application: the executable, the bundled scenes where an installed metavol looks
# for them (PREFIX/share/metavol/data), a desktop entry and its icon, and the documentation.

include(GNUInstallDirs)
install(TARGETS metavol RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/metavol/data FILES_MATCHING PATTERN "*.json" PATTERN "*.md")
install(FILES packaging/metavol.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES packaging/metavol.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/metavol)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/metavol/docs)

# cpack -G DEB (run in the build folder) makes metavol_VERSION_ARCH.deb; dpkg-shlibdeps finds the runtime
# libraries it needs, so apt install ./metavol_*.deb pulls them in.
set(CPACK_PACKAGE_NAME metavol)
set(CPACK_PACKAGE_VENDOR "MetaVol")
set(CPACK_PACKAGE_CONTACT "MetaVol maintainers <metavol@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Volume-preserving metaball liquids (Tong, Kaneda and Yamashita 2002)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# dpkg-shlibdeps sees no Python in an extension module: it is loaded by the interpreter it was built for.
if(METAVOL_PYTHON)
  math(EXPR METAVOL_NEXT_PYTHON_MINOR "${Python_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), python3 (<< ${Python_VERSION_MAJOR}.${METAVOL_NEXT_PYTHON_MINOR}), python3-numpy")
endif()
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
include(CPack)
