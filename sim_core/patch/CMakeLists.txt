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
  WavefrontSweep.cpp
  WavefrontSweep.h
  Shadows.cpp
  Shadows.h
  TerrainMesh.cpp
  TerrainMesh.h
)
# sqrt inline as one instruction (no errno to set) in the sweeps' per-pixel loops, and floor
# vectorised in the plan view's texture loop (GCC vectorises floor only without trapping math):
# the IEEE results are the same (see sim_core/sar/CMakeLists.txt for the same flags and why
# TARGET_DIRECTORY).
set_source_files_properties(RadialShadows.cpp WavefrontSweep.cpp PlanView.cpp TARGET_DIRECTORY sarsnap_core PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
