# sar/: the SAR stages (incidence, brightening, far shore, blur, noise, gain, radar modes), request and pipeline.
target_sources(sarsnap_core PRIVATE
  Blur.cpp
  Blur.h
  Brightening.cpp
  Brightening.h
  Stripes.h
  FarShore.cpp
  FarShore.h
  Gain.cpp
  Gain.h
  Incidence.cpp
  Incidence.h
  Noise.cpp
  Noise.h
  RadarModes.cpp
  RadarModes.h
  RequestFields.cpp
  RequestFields.h
  RequestValidation.cpp
  RequestValidation.h
  Snapshot.cpp
  Snapshot.h
  SnapshotParams.cpp
  SnapshotParams.h
  SnapshotPipeline.cpp
  SnapshotPipeline.h
  SnapshotRequest.cpp
  SnapshotRequest.h
)
# Incidence's I.N rows vectorise only when sqrt need not set errno and selected-away divisions may
# be evaluated (checked with -fopt-info-vec): neither flag changes an IEEE result.
# The same for the row loops of Ro, the merge and the far-shore and brightening masks.
# TARGET_DIRECTORY: source properties are per directory, and the target is made in sim_core/
# (without it the flags would silently not apply).
set_source_files_properties(Incidence.cpp FarShore.cpp Brightening.cpp TARGET_DIRECTORY sarsnap_core PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
