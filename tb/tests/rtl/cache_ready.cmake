# cmake -DCACHE=<dir> -DENTRIES=<n> -P cache_ready.cmake: fails unless <dir> holds n complete
# Verilated entries (<hash>/device.so), naming what it found.
file(GLOB libraries "${CACHE}/*/device.so")
list(LENGTH libraries found)
if(found LESS ENTRIES)
  message(FATAL_ERROR "${CACHE} holds ${found} of the ${ENTRIES} entries the rtl tests load: "
                      "see the rtl_model_cache_* tests for why a build failed")
endif()
message(STATUS "${found} entries in ${CACHE}")
