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
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE sarsnap_test_support sarsnap_core ${T_LIBS})
  target_include_directories(${name} PRIVATE ${GeographicLib_INCLUDE_DIRS})
  add_test(NAME ${name} COMMAND ${name})
  # GUI tests draw in a real X window (the README's test command runs ctest under xvfb-run);
  # the others need no display at all.
  if("gui" IN_LIST T_LABELS)
    set(platform xcb)
  else()
    set(platform offscreen)
  endif()
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}"
    TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=${platform};XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config;SARSNAP_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache;SARSNAP_CLI=$<TARGET_FILE:sarsnap-cli>;SARSNAP_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
endfunction()

sarsnap_add_test(test_dem SOURCES test_dem.cpp LABELS core)
sarsnap_add_test(test_features SOURCES test_features.cpp LABELS core)
sarsnap_add_test(test_geometry SOURCES test_geometry.cpp LIBS ${GeographicLib_LIBRARIES} LABELS core)
sarsnap_add_test(test_scene SOURCES test_scene.cpp LABELS core)
sarsnap_add_test(test_pipeline SOURCES test_pipeline.cpp LABELS core)
sarsnap_add_test(test_validation SOURCES test_validation.cpp LIBS sarsnap_referees LABELS core)
sarsnap_add_test(test_hardcases SOURCES test_hardcases.cpp LABELS core)
sarsnap_add_test(test_cli SOURCES test_cli.cpp LABELS cli)
sarsnap_add_test(test_requestmodel SOURCES test_requestmodel.cpp LIBS sarsnap_app ${GeographicLib_LIBRARIES} LABELS app)
sarsnap_add_test(test_mainwindow SOURCES test_mainwindow.cpp LIBS sarsnap_app ${GeographicLib_LIBRARIES} LABELS gui)

# Google Benchmark micro-benchmarks of the hot stages: built when the library is present, never
# registered with CTest (timings are printed, not asserted).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(sarsnap_microbench microbench.cpp)
  target_link_libraries(sarsnap_microbench PRIVATE sarsnap_core benchmark::benchmark)
endif()

# The layering rule (sim_core folders include only downward; no Qt/VTK; the GUI never links the
# referees) and the CLI's output bytes against the record taken before the restructuring.
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh)
add_test(NAME output_hashes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/output_hashes.sh
         $<TARGET_FILE:sarsnap-cli> ${SARSNAP_DEFAULT_DATA_DIR} check)
set_tests_properties(layering output_hashes PROPERTIES LABELS "structure" TIMEOUT 300
  ENVIRONMENT "SARSNAP_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache;SARSNAP_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
sarsnap_add_test(test_request_validation SOURCES test_request_validation.cpp LABELS core)
sarsnap_add_test(test_cancellation SOURCES test_cancellation.cpp LABELS core)
sarsnap_add_test(test_support SOURCES test_support.cpp LABELS core)
sarsnap_add_test(test_random_requests SOURCES test_random_requests.cpp LABELS core)

# Fuzz targets and the replay of their kept inputs (tests/fuzz/).
add_subdirectory(fuzz)

# The visual database's terrain mesh and the correlated vs high-density modes (no VTK), and the
# out-the-window view in VTK (real window under Xvfb with Mesa).
sarsnap_add_test(test_terrain_mesh SOURCES test_terrain_mesh.cpp LABELS core)
sarsnap_add_test(test_perspective SOURCES test_perspective.cpp LIBS sarsnap_app VTK::RenderingCore VTK::CommonCore LABELS gui)
