# The mesh module: isosurfaces with VTK, the CGAL cross-check, the writers. The only part of core that
# touches VTK and CGAL; both are linked PRIVATE and no public header here includes them.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel ImagingHybrid FiltersCore IOXML IOPLY IOGeometry)
find_package(CGAL REQUIRED)

file(GLOB METAVOL_MESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(metavol_mesh STATIC ${METAVOL_MESH_SOURCES})
target_link_libraries(metavol_mesh
  PUBLIC metavol_core
  PRIVATE ${VTK_LIBRARIES} CGAL::CGAL nlohmann_json::nlohmann_json metavol_warnings)
set_target_properties(metavol_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
vtk_module_autoinit(TARGETS metavol_mesh MODULES ${VTK_LIBRARIES})
