# sarsnap-cli: command line tool on sarsnap_core only (no Qt), for batch runs and benchmarks.
add_executable(sarsnap-cli)
target_sources(sarsnap-cli PRIVATE
  cli/CliArgs.cpp
  cli/CliMain.cpp
  cli/CliRequest.cpp
  cli/PatchCommand.cpp
  cli/SceneInfoCommand.cpp
)
target_include_directories(sarsnap-cli PRIVATE cli)
target_link_libraries(sarsnap-cli PRIVATE sarsnap_core GDAL::GDAL)
target_compile_options(sarsnap-cli PRIVATE -Wall -Wextra)

# sarsnap: the workstation GUI.
qt_add_executable(sarsnap)
target_sources(sarsnap PRIVATE main.cpp MainWindow.cpp MainWindow.h)
target_compile_definitions(sarsnap PRIVATE SARSNAP_VERSION="${PROJECT_VERSION}")
target_link_libraries(sarsnap PRIVATE sarsnap_widgets sarsnap_core Qt6::Widgets Qt6::Concurrent)

install(TARGETS sarsnap sarsnap-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
