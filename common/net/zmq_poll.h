// zmq::poll that returns (instead of throwing) when a signal interrupts it, so that the caller's
// loop sees its stop flag and shuts down cleanly.
#pragma once

#include <cerrno>
#include <chrono>
#include <vector>

#include <zmq.hpp>

namespace bipedevo {

inline void poll_interruptible(std::vector<zmq::pollitem_t>& items, std::chrono::milliseconds timeout) {
  try {
    zmq::poll(items, timeout);
  } catch (const zmq::error_t& error) {
    if (error.num() != EINTR) throw;
    for (auto& item : items) item.revents = 0;
  }
}

}  // namespace bipedevo
