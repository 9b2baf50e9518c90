# exercise/: exercise files (trials and their targets) and trainees' results (navigation-update task).
target_sources(sarsnap_core PRIVATE
  Exercise.cpp
  Exercise.h
  ExerciseResults.cpp
  ExerciseResults.h
)
