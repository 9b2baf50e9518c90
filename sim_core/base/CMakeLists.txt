# base/: errors, units, geodesy, JSON, resources, progress/cancel, kernels, random numbers, Horn gradient.
target_sources(sarsnap_core PRIVATE
  AtomicFiles.cpp
  AtomicFiles.h
  Error.h
  Geo.cpp
  Geo.h
  Horn.h
  JsonUtil.cpp
  JsonUtil.h
  Kernel.cpp
  Kernel.h
  Knots.h
  HugePageLayers.cpp
  HugePageLayers.h
  Memory.cpp
  Memory.h
  OpenCvThreads.cpp
  OpenCvThreads.h
  Ownship.h
  Progress.h
  Random.h
  ReleaseOnUnwind.h
  Resources.cpp
  Resources.h
  UninitializedVector.h
  Units.h
)
