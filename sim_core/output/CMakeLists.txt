# output/: GeoTIFF/PNG/JSON writers.
target_sources(sarsnap_core PRIVATE
  CoverageWriter.cpp
  CoverageWriter.h
  SensorWriter.cpp
  SensorWriter.h
  SnapshotWriter.cpp
  SnapshotWriter.h
)
