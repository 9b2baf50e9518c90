# Default tables, installed to share/sarsnap (looked up at run time, see sim_core/Resources.cpp),
# and the desktop integration.
install(FILES materials.json reflectivity.json radar_modes.json thermal.json colours.json DESTINATION ${CMAKE_INSTALL_DATADIR}/sarsnap)
install(DIRECTORY mappings DESTINATION ${CMAKE_INSTALL_DATADIR}/sarsnap)
install(FILES icons/sarsnap.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/sarsnap.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
