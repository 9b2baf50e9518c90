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
# they waited on the gathers (a third of the sweep's samples on one vsubps after them), and
# built from scalar loads, as here, the sweep takes 0.85 to 0.9 of the time (sarsnap_microbench
# BM_ShadowsDefault, this machine). The plan view's post gathers are faster as gathers (0.9).
# The tuning flag (GCC only; clang has none) changes which instructions load, not any result.
set_source_files_properties(WavefrontSweep.cpp TARGET_DIRECTORY sarsnap_core PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;$<$<CXX_COMPILER_ID:GNU>:-mtune-ctrl=^use_gather>")
