# helmwave_render: VTK scene building, offscreen window factory, PNG export and image comparison.
# VTK only (no Qt, no OSMesa): the GUI draws the same scenes in its QVTKOpenGLNativeWidget; headless tools
# get their OpenGL context from helmwave_headless (ui/headless), which registers itself with the factory.
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(helmwave_render STATIC ${render_sources})
target_include_directories(helmwave_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(helmwave_render
  PUBLIC helmwave_mesh helmwave_common
         VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::RenderingCore VTK::RenderingOpenGL2
         VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingAnnotation VTK::IOImage VTK::ImagingCore
         VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
         VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
  PRIVATE helmwave_warnings)
# The maneuver result type is a header of core/maneuvering; link the library when it has sources.
if(TARGET helmwave_maneuvering)
  target_link_libraries(helmwave_render PUBLIC helmwave_maneuvering)
endif()
# disturbance_history.cpp reads the direct coupling's wave problem (the captured disturbance snapshots).
target_link_libraries(helmwave_render PUBLIC helmwave_coupling)
# Registers the VTK object-factory overrides (OpenGL2 render window, FreeType text, OpenGL2 context
# device) in every translation unit of this library that includes a VTK module header.
vtk_module_autoinit(TARGETS helmwave_render MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingAnnotation)
