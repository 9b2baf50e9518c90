# sarsnap-cli: command line tool on sarsnap_core only (no Qt), for batch runs and benchmarks.
add_executable(sarsnap-cli)
target_sources(sarsnap-cli PRIVATE
  cli/BatchCommand.cpp
  cli/BenchCommand.cpp
  cli/BenchProfile.cpp
  cli/CliArgs.cpp
  cli/CliMain.cpp
  cli/CliRequest.cpp
  cli/CoverageCommand.cpp
  cli/ExerciseCommand.cpp
  cli/ParamsCommand.cpp
  cli/PatchCommand.cpp
  cli/SceneInfoCommand.cpp
  cli/SensorBenchCommand.cpp
  cli/SnapshotCommand.cpp
  cli/SweepCommand.cpp
  cli/ValidateCommand.cpp
  cli/WorkbenchBenchCommand.cpp
)
target_include_directories(sarsnap-cli PRIVATE cli)
target_link_libraries(sarsnap-cli PRIVATE sarsnap_referees sarsnap_core GDAL::GDAL)
# `render` needs the out-the-window scene (VTK); a CLI built without the GUI says so instead.
if(SARSNAP_GUI)
  target_sources(sarsnap-cli PRIVATE cli/RenderCommand.cpp)
  target_link_libraries(sarsnap-cli PRIVATE sarsnap_otw)
  target_compile_definitions(sarsnap-cli PRIVATE SARSNAP_WITH_OTW=1)
else()
  target_compile_definitions(sarsnap-cli PRIVATE SARSNAP_WITH_OTW=0)
endif()
install(TARGETS sarsnap-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(NOT SARSNAP_GUI)
  return()
endif()

# The window and its wiring are a library so GUI tests drive the very same code; the German
# translation is compiled into it (qrc :/i18n/sarsnap_de.qm).
add_library(sarsnap_app STATIC)
target_sources(sarsnap_app PRIVATE
  BackgroundJobs.cpp BackgroundJobs.h
  CoverageController.cpp CoverageController.h
  ExerciseController.cpp ExerciseController.h
  FieldEditors.cpp FieldEditors.h
  FileDialogs.cpp FileDialogs.h
  InstructorPin.cpp InstructorPin.h
  Labels.cpp Labels.h
  MainWindow.cpp MainWindow.h
  RequestModel.cpp RequestModel.h
  SessionAutosave.cpp SessionAutosave.h
  Settings.h
  SnapshotController.cpp SnapshotController.h
  Startup.cpp Startup.h
  TraineeView.cpp TraineeView.h
  panels/ExercisePanel.cpp panels/ExercisePanel.h panels/TrialAnswerView.cpp panels/TrialAnswerView.h
  panels/CorrelationPanel.cpp panels/CorrelationPanel.h
  panels/HistoryModel.cpp panels/HistoryModel.h
  panels/HistoryPanel.cpp panels/HistoryPanel.h
  panels/RequestPanel.cpp panels/RequestPanel.h
  panels/SarPanel.cpp panels/SarPanel.h
  panels/PerspectivePanel.cpp panels/PerspectivePanel.h
  panels/WorkbenchPanel.cpp panels/WorkbenchPanel.h panels/ThermalEditor.cpp panels/ThermalEditor.h
  panels/workbench/WorkbenchPage.cpp panels/workbench/WorkbenchPage.h
  panels/workbench/PresetBar.cpp panels/workbench/PresetBar.h
  panels/workbench/PresetsPage.cpp panels/workbench/PresetsPage.h
  panels/workbench/FarShorePage.cpp panels/workbench/FarShorePage.h
  panels/workbench/BrighteningPage.cpp panels/workbench/BrighteningPage.h
  panels/workbench/BlurPage.cpp panels/workbench/BlurPage.h
  panels/workbench/IncidencePage.cpp panels/workbench/IncidencePage.h
  panels/workbench/NoisePage.cpp panels/workbench/NoisePage.h
  panels/workbench/RadarModeTableModel.cpp panels/workbench/RadarModeTableModel.h
  panels/workbench/ShadowPage.cpp panels/workbench/ShadowPage.h
  panels/workbench/KernelPresets.cpp panels/workbench/KernelPresets.h
  panels/SweepDialog.cpp panels/SweepDialog.h panels/ABComparePanel.cpp panels/ABComparePanel.h
)
target_include_directories(sarsnap_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sarsnap_app PUBLIC sarsnap_widgets sarsnap_core Qt6::Widgets Qt6::Concurrent)
qt_add_translations(sarsnap_app TS_FILES ${PROJECT_SOURCE_DIR}/translations/sarsnap_de.ts
  RESOURCE_PREFIX /i18n
  SOURCES
    main.cpp CoverageController.cpp ExerciseController.cpp FileDialogs.cpp InstructorPin.cpp Labels.cpp MainWindow.cpp
    RequestModel.cpp SessionAutosave.cpp SnapshotController.cpp Startup.cpp TraineeView.cpp
    panels/CorrelationPanel.cpp panels/ExercisePanel.cpp panels/TrialAnswerView.cpp panels/HistoryModel.cpp panels/HistoryPanel.cpp
    panels/PerspectivePanel.cpp panels/RequestPanel.cpp panels/SarPanel.cpp panels/WorkbenchPanel.cpp panels/ThermalEditor.cpp
    panels/SweepDialog.cpp panels/ABComparePanel.cpp
    panels/workbench/PresetBar.cpp panels/workbench/PresetsPage.cpp panels/workbench/FarShorePage.cpp
    panels/workbench/BrighteningPage.cpp panels/workbench/BlurPage.cpp panels/workbench/IncidencePage.cpp
    panels/workbench/NoisePage.cpp panels/workbench/RadarModeTableModel.cpp panels/workbench/ShadowPage.cpp
    panels/workbench/KernelPresets.cpp
    ${PROJECT_SOURCE_DIR}/widgets/CurveEditor.cpp ${PROJECT_SOURCE_DIR}/widgets/KernelEditor.cpp
    ${PROJECT_SOURCE_DIR}/widgets/NoiseHistogram.cpp ${PROJECT_SOURCE_DIR}/widgets/PsfPreview.cpp ${PROJECT_SOURCE_DIR}/widgets/SquintDial.cpp
    ${PROJECT_SOURCE_DIR}/widgets/GainHistogram.cpp ${PROJECT_SOURCE_DIR}/widgets/LinkedViews.cpp
    ${PROJECT_SOURCE_DIR}/widgets/MapPainter.cpp ${PROJECT_SOURCE_DIR}/widgets/MapView.cpp
    ${PROJECT_SOURCE_DIR}/widgets/PerspectiveView.cpp ${PROJECT_SOURCE_DIR}/widgets/SarView.cpp
  LUPDATE_OPTIONS -no-obsolete)

qt_add_executable(sarsnap)
target_sources(sarsnap PRIVATE main.cpp)
target_compile_definitions(sarsnap PRIVATE SARSNAP_VERSION="${PROJECT_VERSION}")
target_link_libraries(sarsnap PRIVATE sarsnap_app)

install(TARGETS sarsnap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
