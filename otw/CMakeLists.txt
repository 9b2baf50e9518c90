# sarsnap_otw: the out-the-window scene in VTK without Qt, so sarsnap-cli renders it offscreen
# and the PerspectiveView widget (widgets/) shows it; links sim_core (sim_core never links VTK).
add_library(sarsnap_otw STATIC OtwScene.cpp OtwScene.h)
target_include_directories(sarsnap_otw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sarsnap_otw PUBLIC sarsnap_core
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
          VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS sarsnap_otw MODULES VTK::RenderingOpenGL2)
