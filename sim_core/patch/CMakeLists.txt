# patch/: what every sensor shares: patch geometry, sampling, the plan view, the visibility engine (shadows).
target_sources(sarsnap_core PRIVATE
  Coverage.cpp
  Coverage.h
  FeatureRaster.cpp
  FeatureRaster.h
  PatchGeometry.cpp
  PatchGeometry.h
  PatchParams.h
  OuterFeatures.cpp
  OuterFeatures.h
  PatchSampling.cpp
  PatchSampling.h
  PlanView.cpp
  PlanView.h
  RadialShadows.cpp
  RadialShadows.h
  Shadows.cpp
  Shadows.h
  TerrainMesh.cpp
  TerrainMesh.h
)
