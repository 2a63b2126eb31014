# The translations are complete and current (issue: languages): see check_ts.sh.
add_test(NAME translations_complete
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_ts.sh $<TARGET_FILE:Qt6::lupdate>
                 $<TARGET_FILE:Qt6::lrelease> ${PROJECT_SOURCE_DIR})
