#include "common/ode_handle.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "common/logging.h"

namespace bipedevo {
namespace {

void ode_message(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  // ODE's Dantzig solver reports "LCP internal error" under low torque ceilings: it recovers,
  // so these are warnings, rate-limited by spdlog's sink rather than printed raw to stderr.
  log::get()->warn("ODE message {}: {}", errnum, text);
}

void ode_debug(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  log::get()->error("ODE internal error {}: {}", errnum, text);
}

}  // namespace

void ensure_ode_ready_for_this_thread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(&ode_message);
    dSetErrorHandler(&ode_debug);
    dSetDebugHandler(&ode_debug);
  });
  thread_local bool allocated = false;
  if (!allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    allocated = true;
  }
}

}  // namespace bipedevo
