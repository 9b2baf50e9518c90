# sensors/: the visual and infrared sensors on the SAR's own plan view and visibility engine:
# the sun (NOAA), the environment, sun shadows, the visual plan view, the thermal model and its
# cached 24-hour tables, band radiance, the IR plan view, and the pipeline that caches them.
target_sources(sarsnap_core PRIVATE
  Atmosphere.cpp
  Atmosphere.h
  BandRadiance.cpp
  BandRadiance.h
  Environment.cpp
  Environment.h
  IrView.cpp
  IrView.h
  MaterialColours.cpp
  MaterialColours.h
  SensorPipeline.cpp
  SensorPipeline.h
  SensorSurface.cpp
  SensorSurface.h
  SensorViews.h
  SolarPosition.cpp
  SolarPosition.h
  ThermalMaterials.cpp
  ThermalMaterials.h
  ThermalModel.cpp
  ThermalModel.h
  ThermalTables.cpp
  ThermalTables.h
  VisualView.cpp
  VisualView.h
)
