// Under AddressSanitizer only: tells ASan again that the thread runs on its own (main) stack
// once sc_start() has returned.
//
// Why: Debian's SystemC 2.3.4 runs SC_THREADs as QuickThreads coroutines on mmap'ed stacks and
// reports each switch to ASan through weak __sanitizer_start/finish_switch_fiber calls. After the
// simulation those annotations leave ASan's idea of the thread's stack at a coroutine's stack:
// the next exception thrown on the real stack prints "ASan is ignoring requested
// __asan_handle_no_return: stack type: default top: <coroutine stack> ... size: <negative>"
// and then a false stack-buffer-overflow inside ASan's own sigaltstack() call
// (github.com/google/sanitizers/issues/189; issue 18, test cli.board_vcd_full_disk). The
// stack is bdda's own and correct; only ASan's bookkeeping is stale, so it is set right here with
// the same public fiber interface (sanitizer/common_interface_defs.h).
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>
#endif

namespace bdda::sc {

inline void asan_back_on_main_stack() {
#if defined(__SANITIZE_ADDRESS__)
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) != 0) return;
  void* bottom = nullptr;
  size_t size = 0;
  const bool ok = pthread_attr_getstack(&attr, &bottom, &size) == 0;
  pthread_attr_destroy(&attr);
  if (!ok) return;
  void* fake_stack = nullptr;
  __sanitizer_start_switch_fiber(&fake_stack, bottom, size);
  __sanitizer_finish_switch_fiber(fake_stack, nullptr, nullptr);
#endif
}

}  // namespace bdda::sc
