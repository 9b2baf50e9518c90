# One Qt Test executable per unit, registered with CTest by sarsnap_add_test(). Every test runs
# with its own default-scene cache and the path to ../shared/data
# (tests needing that data skip with a message where it is absent).
set(SARSNAP_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
set(SARSNAP_TEST_TMP "${CMAKE_CURRENT_BINARY_DIR}/tmp")

add_library(sarsnap_test_support STATIC TestSupport.cpp TestSupport.h PipelineFixtures.cpp PipelineFixtures.h)
target_include_directories(sarsnap_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sarsnap_test_support PUBLIC
  SARSNAP_DEFAULT_DATA_DIR="${SARSNAP_DEFAULT_DATA_DIR}"
  SARSNAP_TEST_TMP="${SARSNAP_TEST_TMP}")
target_link_libraries(sarsnap_test_support PUBLIC Qt6::Test GDAL::GDAL sarsnap_core)

function(sarsnap_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  math(EXPR qt_timeout_ms "(${T_TIMEOUT} - 10) * 1000")
  # OpenCvThreadsAtStart: OPENCV_FOR_THREADS_NUM applied before main (base/OpenCvThreads.h).
  add_executable(${name} ${T_SOURCES} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/OpenCvThreadsAtStart.cpp)
  target_link_libraries(${name} PRIVATE sarsnap_test_support sarsnap_core ${T_LIBS})
  target_include_directories(${name} PRIVATE ${GeographicLib_INCLUDE_DIRS})
  add_test(NAME ${name} COMMAND ${name})
  # GUI tests draw in a real X window (packaging/test.sh runs ctest under xvfb-run);
  # the others need no display at all.
  if("gui" IN_LIST T_LABELS)
    set(platform xcb)
  else()
    set(platform offscreen)
  endif()
  # One hang guard: Qt Test's per-function watchdog (300 s by default, which the 1,000-cycle GUI
  # soak outlasted at a load of 10) fires just before CTest's TIMEOUT (600 s unless TIMEOUT says),
  # with its stack trace.
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}"
    TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=${qt_timeout_ms};QT_QPA_PLATFORM=${platform};XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/data/${name};SARSNAP_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache;SARSNAP_CLI=$<TARGET_FILE:sarsnap-cli>;SARSNAP_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
  # Exit 77 is CTest's Skipped for a test whose main is SARSNAP_TEST_MAIN (TestSupport.h: none of
  # its functions passed, some skipped for absent ../shared/data). Not for a plain QTEST_MAIN,
  # whose exit code is its failure count: 77 failures must not read as a skip.
  foreach(src ${T_SOURCES})
    get_filename_component(src "${src}" ABSOLUTE)
    file(STRINGS "${src}" main REGEX "^SARSNAP_TEST_MAIN\\(")
    if(main)
      set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endforeach()
endfunction()

sarsnap_add_test(test_dem SOURCES test_dem.cpp LABELS core)
sarsnap_add_test(test_features SOURCES test_features.cpp LABELS core)
sarsnap_add_test(test_geometry SOURCES test_geometry.cpp LIBS ${GeographicLib_LIBRARIES} LABELS core)
sarsnap_add_test(test_scene SOURCES test_scene.cpp LABELS core)
sarsnap_add_test(test_pipeline SOURCES test_pipeline.cpp LABELS core)
sarsnap_add_test(test_shadow_sweeps SOURCES test_shadow_sweeps.cpp LABELS core)
sarsnap_add_test(test_validation SOURCES test_validation.cpp LIBS sarsnap_referees LABELS core)
sarsnap_add_test(test_hardcases SOURCES test_hardcases.cpp LABELS core)
sarsnap_add_test(test_cli SOURCES test_cli.cpp LABELS cli)
sarsnap_add_test(test_requestmodel SOURCES test_requestmodel.cpp LIBS sarsnap_app ${GeographicLib_LIBRARIES} LABELS app)
sarsnap_add_test(test_mainwindow SOURCES test_mainwindow.cpp LIBS sarsnap_app ${GeographicLib_LIBRARIES} LABELS gui)

# Google Benchmark micro-benchmarks of the hot stages: built when the library is present, never
# registered with CTest (timings are printed, not asserted).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  # OpenCvThreadsAtStart: OPENCV_FOR_THREADS_NUM=1 gives true one-thread figures (Debian's
  # OpenCV with TBB ignores the variable by itself).
  add_executable(sarsnap_microbench microbench.cpp OpenCvThreadsAtStart.cpp)
  target_link_libraries(sarsnap_microbench PRIVATE sarsnap_core benchmark::benchmark)
endif()

# The layering rule (sim_core folders include only downward; no Qt/VTK; the GUI never links the
# referees) and the CLI's outputs (decoded pixels and georeference) against the record.
# The CLI reference in docs/ is the commands' own --help, regenerated and compared.
add_test(NAME cli_reference COMMAND ${PROJECT_SOURCE_DIR}/docs/gen-cli-reference.sh --check $<TARGET_FILE:sarsnap-cli> ${PROJECT_SOURCE_DIR}/docs/cli.md)
set_tests_properties(cli_reference PROPERTIES LABELS "structure" TIMEOUT 120)
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh)
# Hashed: decoded pixels and georeference (golden/raster_digest.cpp), not encoded bytes. The
# real-data cases are their own test, Skipped (77) where ../shared/data is absent.
add_executable(sarsnap_raster_digest golden/raster_digest.cpp)
target_link_libraries(sarsnap_raster_digest PRIVATE GDAL::GDAL)
add_test(NAME output_hashes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/output_hashes.sh
         $<TARGET_FILE:sarsnap-cli> $<TARGET_FILE:sarsnap_raster_digest> ${SARSNAP_DEFAULT_DATA_DIR} check default)
add_test(NAME output_hashes_data COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/output_hashes.sh
         $<TARGET_FILE:sarsnap-cli> $<TARGET_FILE:sarsnap_raster_digest> ${SARSNAP_DEFAULT_DATA_DIR} check data)
set_tests_properties(layering output_hashes output_hashes_data PROPERTIES LABELS "structure" TIMEOUT 300
  ENVIRONMENT "SARSNAP_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache;SARSNAP_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
set_tests_properties(output_hashes_data PROPERTIES SKIP_RETURN_CODE 77)
# The golden requests under qemu as CPUs without AVX-512 and without AVX, byte for byte against the
# native run (skips, 77, without qemu-x86_64). Not for -march=native builds, which are not meant to
# run elsewhere, nor sanitizer builds, whose runtimes do not run under qemu-user.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT SARSNAP_NATIVE_ARCH AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME cpu_portability COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/portability/cpu_portability.sh
           $<TARGET_FILE:sarsnap-cli> ${SARSNAP_DEFAULT_DATA_DIR})
  set_tests_properties(cpu_portability PROPERTIES LABELS "portability" TIMEOUT 600 SKIP_RETURN_CODE 77
    ENVIRONMENT "SARSNAP_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache;SARSNAP_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
endif()
sarsnap_add_test(test_request_validation SOURCES test_request_validation.cpp LABELS core)
sarsnap_add_test(test_request_fields SOURCES test_request_fields.cpp LABELS core)
sarsnap_add_test(test_cancellation SOURCES test_cancellation.cpp LABELS core)
sarsnap_add_test(test_support SOURCES test_support.cpp LABELS core)
sarsnap_add_test(test_random_requests SOURCES test_random_requests.cpp LABELS core)
sarsnap_add_test(test_coverage SOURCES test_coverage.cpp LABELS core)
sarsnap_add_test(test_exercise SOURCES test_exercise.cpp LABELS core)
sarsnap_add_test(test_exercise_gui SOURCES test_exercise_gui.cpp LIBS sarsnap_app ${GeographicLib_LIBRARIES} LABELS gui)
# The trainee view as a lock (its own window, the instructor's PIN) and as a second display.
sarsnap_add_test(test_trainee_lock SOURCES test_trainee_lock.cpp TraineeDialogs.h LIBS sarsnap_app LABELS gui)
target_compile_definitions(test_trainee_lock PRIVATE SARSNAP_GUI="$<TARGET_FILE:sarsnap>")
add_dependencies(test_trainee_lock sarsnap)
sarsnap_add_test(test_workbench_gui SOURCES test_workbench_gui.cpp LIBS sarsnap_app LABELS gui)

# Fuzz targets and the replay of their kept inputs (tests/fuzz/).
add_subdirectory(fuzz)
sarsnap_add_test(test_session_restore SOURCES test_session_restore.cpp LIBS sarsnap_app LABELS app)
# A hang guard, not a bound: 1,000 cycles took 560 s and over 600 s beside the suite at a load of 8 to 10.
sarsnap_add_test(test_soak_gui SOURCES test_soak_gui.cpp LIBS sarsnap_app LABELS app TIMEOUT 1800)
sarsnap_add_test(test_batch SOURCES test_batch.cpp LABELS cli)
target_compile_definitions(test_batch PRIVATE SARSNAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A real single-node Slurm (slurm-wlm + munge, started by the script on localhost): a job array
# over a 200-job file, byte-identical to one process, and a killed task resumed. Skips (77) where
# Slurm cannot start. Run alone: its four tasks on two cores would otherwise slow a test running
# beside it (and its kill of a task mid-run needs the task still running).
add_test(NAME slurm_array COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array.sh $<TARGET_FILE:sarsnap-cli>)
set_tests_properties(slurm_array PROPERTIES LABELS "cli;slurm" TIMEOUT 400 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
  ENVIRONMENT "SARSNAP_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache;SARSNAP_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
sarsnap_add_test(test_sensors SOURCES test_sensors.cpp LABELS core)
sarsnap_add_test(test_correlation SOURCES test_correlation.cpp LIBS sarsnap_app LABELS gui)
# These two print latencies (cancellation, the GUI thread while a snapshot runs) rather than
# bound them (a wall-clock bound measures the neighbour on this 2-core machine: test_cancellation
# took 122 to 292 ms at a load of 7 to 11; the bound is sarsnap-cli bench's). Still run alone so
# that the printed figures mean something, and each makes 4096 `reference` runs (test_cancellation
# peaks at 3.9 GB resident).
set_tests_properties(test_cancellation test_mainwindow PROPERTIES RUN_SERIAL TRUE)

# The visual database's terrain mesh and the correlated vs high-density modes (no VTK), and the
# out-the-window view in VTK (real window under Xvfb with Mesa).
sarsnap_add_test(test_terrain_mesh SOURCES test_terrain_mesh.cpp LABELS core)
sarsnap_add_test(test_surface_normals SOURCES test_surface_normals.cpp LABELS core)
sarsnap_add_test(test_footprints SOURCES test_footprints.cpp LABELS core)
sarsnap_add_test(test_perspective SOURCES test_perspective.cpp LIBS sarsnap_app VTK::RenderingCore VTK::CommonCore LABELS gui)
sarsnap_add_test(test_study SOURCES test_study.cpp LABELS core)
sarsnap_add_test(test_effects SOURCES test_effects.cpp LABELS core)
sarsnap_add_test(test_sweep SOURCES test_sweep.cpp LABELS cli)
