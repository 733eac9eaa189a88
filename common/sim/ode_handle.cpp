#include "common/sim/ode_handle.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "common/util/logging.h"

namespace bipedevo {
namespace {

// ODE calls these from any evaluation thread; one count for the process, like the handlers.
log::Throttle g_ode_messages;

void ode_message(int errnum, const char* msg, va_list ap) {
  // ODE's Dantzig solver reports "LCP internal error" now and then and recovers: counted (the
  // programs log the count when they end), and the text only at debug level, throttled.
  if (!g_ode_messages.allow() || !log::get()->should_log(spdlog::level::debug)) return;
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  log::get()->debug("ODE message {} (#{} so far): {}", errnum, g_ode_messages.count(), text);
}

void ode_debug(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  log::get()->error("ODE internal error {}: {}", errnum, text);
}

}  // namespace

std::uint64_t ode_message_count() { return g_ode_messages.count(); }

void log_ode_message_count() {
  if (const std::uint64_t n = ode_message_count(); n > 0) {
    log::get()->info("ODE's solver reported {} recoverable message(s) (e.g. \"LCP internal error\"); their text at "
                     "--log-level debug", n);
  }
}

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
