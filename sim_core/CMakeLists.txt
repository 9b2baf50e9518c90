# sarsnap_core: the simulation library. No Qt, no VTK (README "Architecture"). One target, in
# folders by layer; a folder includes only itself and the folders below it
# (base < scene < patch < sensors < sar < study < output < exercise < batch), checked by tests/layering/check_layering.sh.
# Includes name the folder: #include "scene/Dem.h".
add_library(sarsnap_core STATIC)
add_subdirectory(base)
add_subdirectory(scene)
add_subdirectory(patch)
add_subdirectory(sensors)
add_subdirectory(sar)
add_subdirectory(study)
add_subdirectory(output)
add_subdirectory(batch)
add_subdirectory(exercise)
target_include_directories(sarsnap_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sarsnap_core
  PUBLIC nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  PRIVATE GDAL::GDAL ${GeographicLib_LIBRARIES})
# cv::Mat layers cross sim_core's boundary (Snapshot), so OpenCV is public; GDAL and
# GeographicLib stay private.
target_include_directories(sarsnap_core PUBLIC ${OpenCV_INCLUDE_DIRS} PRIVATE ${GeographicLib_INCLUDE_DIRS})

# The independent referees (gdal_viewshed, GRASS r.viewshed, gdaldem): their own library, which
# only the command line tool and the tests link (never the GUI).
add_subdirectory(referees)
