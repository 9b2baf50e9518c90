# study/: the experimenter's tools over the SAR pipeline: effect presets, image statistics and
# differences, parameter sweeps. Above sar/ (it runs the pipeline), below output/.
target_sources(sarsnap_core PRIVATE
  EffectPreset.cpp
  EffectPreset.h
  ImageStats.cpp
  ImageStats.h
)
target_sources(sarsnap_core PRIVATE
  Sweep.cpp
  Sweep.h
)
