# sarsnap_core: the simulation library. No Qt, no VTK (see ARCHITECTURE in README.md).
add_library(sarsnap_core STATIC)
target_sources(sarsnap_core PRIVATE
  DefaultScene.cpp
  Dem.cpp
  FeatureMapping.cpp
  FeatureSource.cpp
  Geo.cpp
  ImageEffects.cpp
  Incidence.cpp
  JsonUtil.cpp
  LandCover.cpp
  MaterialTable.cpp
  Memory.cpp
  PatchGeometry.cpp
  PatchSampling.cpp
  PlanView.cpp
  RadialShadows.cpp
  Resources.cpp
  Scene.cpp
  Shadows.cpp
  Snapshot.cpp
  SnapshotParams.cpp
  SnapshotRequest.cpp
  SnapshotWriter.cpp
  Validation.cpp
  VoidFill.cpp
)
target_include_directories(sarsnap_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sarsnap_core PRIVATE
  SARSNAP_SOURCE_RESOURCES="${SARSNAP_SOURCE_RESOURCES}"
  SARSNAP_INSTALL_RESOURCES="${SARSNAP_INSTALL_RESOURCES}")
target_compile_options(sarsnap_core PRIVATE -Wall -Wextra)
target_link_libraries(sarsnap_core
  PUBLIC nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  PRIVATE GDAL::GDAL ${GeographicLib_LIBRARIES})
# cv::Mat layers cross sim_core's boundary (Snapshot), so OpenCV is public; GDAL and
# GeographicLib stay private.
target_include_directories(sarsnap_core PUBLIC ${OpenCV_INCLUDE_DIRS} PRIVATE ${GeographicLib_INCLUDE_DIRS})
