# Builds the .deb, unpacks it into a temporary root and plans an installed example with the
# installed program (issue: install and package). Runs cpack, so it takes some seconds.
find_program(DPKG_DEB dpkg-deb)
if(DPKG_DEB)
  add_test(NAME deb_package_smoke
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_smoke.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(deb_package_smoke PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
