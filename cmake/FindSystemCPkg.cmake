# SystemC and TLM through pkg-config (Debian ships only .pc files); an installed
# SystemCLanguage CMake package is the fallback. Defines the target normgen::systemc, which the
# installed package exports too (its config, normgenConfig.cmake, finds SystemC again the same way).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(SYSTEMC IMPORTED_TARGET systemc>=2.3)
  pkg_check_modules(TLM IMPORTED_TARGET tlm)
endif()

add_library(normgen_systemc INTERFACE)
add_library(normgen::systemc ALIAS normgen_systemc)
set_target_properties(normgen_systemc PROPERTIES EXPORT_NAME systemc)
if(SYSTEMC_FOUND)
  target_link_libraries(normgen_systemc INTERFACE $<BUILD_INTERFACE:PkgConfig::SYSTEMC>)
  if(TLM_FOUND)
    target_link_libraries(normgen_systemc INTERFACE $<BUILD_INTERFACE:PkgConfig::TLM>)
  endif()
  message(STATUS "SystemC ${SYSTEMC_VERSION} from pkg-config")
else()
  find_package(SystemCLanguage CONFIG REQUIRED)
  target_link_libraries(normgen_systemc INTERFACE $<BUILD_INTERFACE:SystemC::systemc>)
  message(STATUS "SystemC from the SystemCLanguage CMake package")
endif()
# Installed: the SystemC that normgenConfig.cmake finds on the user's machine.
target_link_libraries(normgen_systemc INTERFACE $<INSTALL_INTERFACE:normgen::systemc_library>)
# Output drivers spawn a method per delayed output (sc_spawn).
target_compile_definitions(normgen_systemc INTERFACE SC_INCLUDE_DYNAMIC_PROCESSES)
find_package(Threads REQUIRED)
target_link_libraries(normgen_systemc INTERFACE Threads::Threads)
# C++17 is a usage requirement: Debian's libsystemc is built as C++17 and another standard fails to link.
target_compile_features(normgen_systemc INTERFACE cxx_std_17)
