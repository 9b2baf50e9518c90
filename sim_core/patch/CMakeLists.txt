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
  RayFanLattice.cpp
  RayCrossings.cpp
  RayCrossings.h
  RayFanLattice.h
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
set_source_files_properties(RadialShadows.cpp PlanView.cpp TARGET_DIRECTORY sarsnap_core PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# The sweep's ray loops sample a row at each ray's crossing: with AVX-512 gathers (-march=native)
# they wait on the gathers, and built from scalar loads, as here, the sweep is faster
# (sarsnap_microbench BM_ShadowsDefault measures it). The plan view's post gathers are faster as
# gathers, so the flag is for this file only.
# The tuning flag (GCC only; clang has none) changes which instructions load, not any result.
set_source_files_properties(WavefrontSweep.cpp TARGET_DIRECTORY sarsnap_core PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;$<$<CXX_COMPILER_ID:GNU>:-mtune-ctrl=^use_gather>")
