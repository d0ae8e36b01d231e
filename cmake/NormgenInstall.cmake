# `cmake --install`: the normgen executable, the model libraries a platform links (normgen::ref,
# normgen::pin, normgen::tlm, normgen::rtl), their public headers under include/normgen/<layer>/,
# the CMake package normgen (normgenConfig.cmake, SameMajorVersion) and normgen.pc. Every installed
# path is relative to the prefix, so the tree can be moved (and packaged by CPack, below).
include(CMakePackageConfigHelpers)

set(NORMGEN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/normgen)
# The layers a platform uses, their library targets and exported names.
set(NORMGEN_PUBLIC_LAYERS ref pin tlm rtl)
foreach(layer ${NORMGEN_PUBLIC_LAYERS} system)
  set_target_properties(normgen_${layer} PROPERTIES EXPORT_NAME ${layer})
  add_library(normgen::${layer} ALIAS normgen_${layer})
endforeach()

# normgen_system (child processes) is normgen_rtl's link dependency, not an API: its library goes,
# its headers stay.
install(TARGETS normgen_ref normgen_pin normgen_tlm normgen_rtl normgen_system normgen_systemc
  EXPORT normgenTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS normgen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer ${NORMGEN_PUBLIC_LAYERS})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/model/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/normgen/${layer}
    FILES_MATCHING PATTERN "*.hpp")
endforeach()

install(EXPORT normgenTargets NAMESPACE normgen:: DESTINATION ${NORMGEN_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/normgenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/normgenConfig.cmake INSTALL_DESTINATION ${NORMGEN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/normgenConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/normgenConfig.cmake ${PROJECT_BINARY_DIR}/package/normgenConfigVersion.cmake
  DESTINATION ${NORMGEN_CMAKE_DIR})

# normgen.pc finds the prefix from its own place (pkg-config's pcfiledir): relocatable too.
file(RELATIVE_PATH NORMGEN_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/normgen.pc.in ${PROJECT_BINARY_DIR}/package/normgen.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/normgen.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# CPack: a .deb and a .tar.gz of the same install. The .deb depends on what the libraries and the
# executable need: libsystemc-dev (SystemC's headers and libsystemc, for a platform that links the
# static libraries) and the shared libraries dpkg-shlibdeps finds in bin/normgen.
set(CPACK_PACKAGE_NAME normgen)
set(CPACK_PACKAGE_VENDOR "normgen")
set(CPACK_PACKAGE_CONTACT "normgen developers <normgen@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SystemC model of the UA 18419 U device for normalized normal vectors")
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libsystemc-dev (>= 2.3)")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "verilator, g++")
set(CPACK_ARCHIVE_FILE_NAME ${CPACK_PACKAGE_NAME}-${PROJECT_VERSION}-Linux)
include(CPack)
