#include "common/sim/ode_handle.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "common/util/logging.h"

namespace bipedevo {
namespace {

// ODE calls these from any evaluation thread; one throttle for the process, like the handlers.
log::Throttle g_ode_messages;

void ode_message(int errnum, const char* msg, va_list ap) {
  // ODE's Dantzig solver reports "LCP internal error" now and then and recovers: a warning, and
  // only the first few and then every 1000th, so that a long run's log stays readable.
  if (!g_ode_messages.allow()) return;
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  log::get()->warn("ODE message {} (#{} so far): {}", errnum, g_ode_messages.count(), text);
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
