# sarsnap_widgets: reusable Qt widgets on top of sarsnap_core.
add_library(sarsnap_widgets STATIC)
target_sources(sarsnap_widgets PRIVATE
  CoverageOverlay.cpp CoverageOverlay.h MapLayer.h
  CurveEditor.cpp CurveEditor.h KernelEditor.cpp KernelEditor.h NoiseHistogram.cpp NoiseHistogram.h
  PsfPreview.cpp PsfPreview.h SquintDial.cpp SquintDial.h
  GainHistogram.cpp GainHistogram.h
  LinkedViews.cpp LinkedViews.h
  MapPainter.cpp MapPainter.h
  MapView.cpp MapView.h
  SarView.cpp SarView.h
  TargetImageView.cpp TargetImageView.h
  TerrainOverview.cpp TerrainOverview.h
  PerspectiveView.cpp PerspectiveView.h PerspectiveViewGl.cpp PerspectiveViewGl.h
)
target_include_directories(sarsnap_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Qt6::OpenGLWidgets and VTK's OpenGL2 for the out-the-window view's QOpenGLWidget host.
find_package(Qt6 6.4 REQUIRED COMPONENTS OpenGLWidgets)
target_link_libraries(sarsnap_widgets PUBLIC sarsnap_core sarsnap_otw Qt6::Widgets Qt6::OpenGLWidgets
  PRIVATE VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2)

# sarsnap_otw: the out-the-window scene in VTK without Qt, so sarsnap-cli renders it offscreen
# and the PerspectiveView widget shows it; links sim_core (sim_core never links VTK).
add_library(sarsnap_otw STATIC OtwScene.cpp OtwScene.h)
target_include_directories(sarsnap_otw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sarsnap_otw PUBLIC sarsnap_core
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
          VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS sarsnap_otw MODULES VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS sarsnap_widgets MODULES VTK::RenderingOpenGL2)
