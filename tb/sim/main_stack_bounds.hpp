#pragma once
// Under AddressSanitizer: after the SystemC kernel has run, ASan's record of the main thread's
// stack is left on the last coroutine stack the kernel switched through (seen as "ASan is ignoring
// requested __asan_handle_no_return: stack type: default top: <a coroutine stack>"), so every later
// throw skips unpoisoning the frames it unwinds, and GCC 12's handler then reports a false
// stack-buffer-underflow in its own sigaltstack call. Telling ASan the main stack's real bounds
// again through the fiber-switch interface restores both; call it after sc_start returns. Without
// ASan this is nothing.
#if defined(__SANITIZE_ADDRESS__)
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>
#endif

namespace normgen::tb {

inline void restore_main_stack_bounds() {
#if defined(__SANITIZE_ADDRESS__)
    pthread_attr_t attributes;
    if (pthread_getattr_np(pthread_self(), &attributes) != 0) return;
    void* bottom = nullptr;
    size_t size = 0;
    const bool known = pthread_attr_getstack(&attributes, &bottom, &size) == 0;
    pthread_attr_destroy(&attributes);
    if (!known) return;
    __sanitizer_start_switch_fiber(nullptr, bottom, size);
    __sanitizer_finish_switch_fiber(nullptr, nullptr, nullptr);
#endif
}

}  // namespace normgen::tb
