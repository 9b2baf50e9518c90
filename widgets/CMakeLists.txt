# sarsnap_widgets: reusable Qt widgets on top of sarsnap_core.
add_library(sarsnap_widgets STATIC)
target_sources(sarsnap_widgets PRIVATE
  CoverageOverlay.cpp CoverageOverlay.h MapLayer.h
  GainHistogram.cpp GainHistogram.h
  LinkedViews.cpp LinkedViews.h
  MapPainter.cpp MapPainter.h
  MapView.cpp MapView.h
  SarView.cpp SarView.h
  TargetImageView.cpp TargetImageView.h
  TerrainOverview.cpp TerrainOverview.h
)
target_include_directories(sarsnap_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sarsnap_widgets PUBLIC sarsnap_core Qt6::Widgets)
