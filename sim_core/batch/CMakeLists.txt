# batch/: many requests in one process, for clusters (docs/experimenter.md "Batch runs"): job files and
# generator specs, shards, locality order, done-records, the runner and the report.
target_sources(sarsnap_core PRIVATE
  BatchJob.cpp
  BatchJob.h
  BatchReport.cpp
  BatchReport.h
  BatchRunner.cpp
  BatchRunner.h
  DoneRecord.cpp
  DoneRecord.h
  JobGenerator.cpp
  JobGenerator.h
  LocalityOrder.cpp
  LocalityOrder.h
  SceneCache.cpp
  SceneCache.h
  Shard.cpp
  Shard.h
)
