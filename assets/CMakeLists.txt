# Installation of what a Linux desktop needs: the program, its examples, scenes and presets, the
# desktop entry, the AppStream metainfo and the icons. Presets are also compiled into the program
# (Qt resources), so the installed program runs from anywhere without these files.
include(GNUInstallDirs)

install(TARGETS balance-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The examples' recordings with them: boat-ride.json reads boat-ride.csv, and weight-shift.tsv is
# the bundled recording to import or assess; not tools/, the scripts that made them.
install(DIRECTORY examples presets DESTINATION ${CMAKE_INSTALL_DATADIR}/balance-studio
        FILES_MATCHING PATTERN "*.json" PATTERN "*.csv" PATTERN "*.tsv" PATTERN "tools" EXCLUDE)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
  install(DIRECTORY scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/balance-studio
          PATTERN "README.md" EXCLUDE PATTERN "*.py" EXCLUDE)
endif()
install(FILES desktop/io.github.gbalance.BalanceStudio.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/io.github.gbalance.BalanceStudio.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(DIRECTORY icons/hicolor DESTINATION ${CMAKE_INSTALL_DATADIR}/icons)

# What Debian asks of every package (lintian): the manual page and the changelog gzipped with
# `gzip -9n` (reproducible), and the machine-readable copyright file, in the package's doc folder.
find_program(BS_GZIP gzip REQUIRED)
set(bs_gzipped)
foreach(pair "${PROJECT_SOURCE_DIR}/docs/balance-studio.1|balance-studio.1.gz"
             "${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog|changelog.gz")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 in)
  list(GET pair 1 out)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${out}
                     COMMAND sh -c "'${BS_GZIP}' -9nc '${in}' > '${CMAKE_CURRENT_BINARY_DIR}/${out}'"
                     DEPENDS ${in} VERBATIM)
  list(APPEND bs_gzipped ${CMAKE_CURRENT_BINARY_DIR}/${out})
endforeach()
add_custom_target(bs_package_docs ALL DEPENDS ${bs_gzipped})
set(bs_docdir ${CMAKE_INSTALL_DATADIR}/doc/balance-studio)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/balance-studio.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz debian/copyright DESTINATION ${bs_docdir})
