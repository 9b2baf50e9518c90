# German translation of the workstation (issue 6 completes it).
qt_add_translations(sarsnap TS_FILES sarsnap_de.ts)
