# output/: GeoTIFF/PNG/JSON writers.
target_sources(sarsnap_core PRIVATE
  SensorWriter.cpp
  SensorWriter.h
  SnapshotWriter.cpp
  SnapshotWriter.h
)
