# The algorithms: plain C++ without Qt. VTK and CGAL stay in mesh/, a library of its own.
file(GLOB METAVOL_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/field/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/volume/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/graph/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/preserve/*.cpp)
add_library(metavol_core STATIC ${METAVOL_CORE_SOURCES})
target_include_directories(metavol_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metavol_core
  PUBLIC Eigen3::Eigen TBB::tbb Boost::headers
  PRIVATE nlohmann_json::nlohmann_json metavol_warnings)
set_target_properties(metavol_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The one place the version is written: the project's, read by version.h.
target_compile_definitions(metavol_core PUBLIC METAVOL_VERSION="${PROJECT_VERSION}")

if(METAVOL_MESH)
  add_subdirectory(mesh)
endif()
