# The installed package and the .deb, each with the examples built against it (docs/install.md).
foreach(mode install deb)
  add_test(NAME install.${mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${mode} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.${mode} PROPERTIES LABELS integration TIMEOUT 600)
endforeach()
