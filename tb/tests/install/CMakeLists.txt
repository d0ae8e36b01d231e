# The installed package and the .deb, each with the examples built against it (docs/install.md).
# Off in the sanitizer build: its installed libraries carry the sanitizers' references, which a
# user's unsanitized project cannot link (the asan preset sets it; so does NORMGEN_PYTHON there,
# as a sanitized module cannot load into an unsanitized Python).
option(NORMGEN_PACKAGE_TESTS "the install and .deb tests (examples built against the installed package)" ON)
if(NOT NORMGEN_PACKAGE_TESTS)
  return()
endif()
foreach(mode install deb)
  add_test(NAME install.${mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${mode} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.${mode} PROPERTIES LABELS integration TIMEOUT 600)
endforeach()
