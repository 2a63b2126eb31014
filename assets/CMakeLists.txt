# Installation of what a Linux desktop needs: the program, its examples, scenes and presets, the
# desktop entry, the AppStream metainfo and the icons. Presets are also compiled into the program
# (Qt resources), so the installed program runs from anywhere without these files.
include(GNUInstallDirs)

install(TARGETS balance-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY examples presets DESTINATION ${CMAKE_INSTALL_DATADIR}/balance-studio
        FILES_MATCHING PATTERN "*.json")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
  install(DIRECTORY scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/balance-studio
          PATTERN "README.md" EXCLUDE PATTERN "*.py" EXCLUDE)
endif()
install(FILES desktop/io.github.gbalance.BalanceStudio.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/io.github.gbalance.BalanceStudio.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(DIRECTORY icons/hicolor DESTINATION ${CMAKE_INSTALL_DATADIR}/icons)
