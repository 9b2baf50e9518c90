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

vtk_module_autoinit(TARGETS sarsnap_widgets MODULES VTK::RenderingOpenGL2)
