# The window: Qt Widgets and a QVTKOpenGLNativeWidget. It only adapts core results into actors and
# widgets; every number it shows comes from core/.
find_package(Qt5 REQUIRED COMPONENTS Widgets OpenGL)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel
  FiltersCore FiltersSources FiltersGeneral
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
  RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D
  InteractionStyle InteractionWidgets
  IOImage IOOggTheora GUISupportQt)

# By layer, each using only those before it: a frame's data and jobs, the 3D view (VTK), the panels, the window.
set(METAVOL_UI_LAYERS frame view panels window)
set(METAVOL_UI_SOURCES)
foreach(layer ${METAVOL_UI_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.h)
  list(APPEND METAVOL_UI_SOURCES ${layer_sources})
endforeach()
add_library(metavol_ui STATIC ${METAVOL_UI_SOURCES})
set_target_properties(metavol_ui PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(metavol_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(metavol_ui
  PUBLIC metavol_core Qt5::Widgets
  PRIVATE Qt5::OpenGL ${VTK_LIBRARIES} metavol_mesh metavol_warnings)
vtk_module_autoinit(TARGETS metavol_ui MODULES ${VTK_LIBRARIES})
