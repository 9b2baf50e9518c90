# output/: GeoTIFF/PNG/JSON writers.
target_sources(sarsnap_core PRIVATE
  CoverageWriter.cpp
  CoverageWriter.h
  SnapshotWriter.cpp
  SnapshotWriter.h
)
