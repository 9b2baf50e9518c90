# Default tables, installed to share/sarsnap (looked up at run time, see sim_core/Resources.cpp).
install(FILES materials.json reflectivity.json radar_modes.json DESTINATION ${CMAKE_INSTALL_DATADIR}/sarsnap)
install(DIRECTORY mappings DESTINATION ${CMAKE_INSTALL_DATADIR}/sarsnap)
