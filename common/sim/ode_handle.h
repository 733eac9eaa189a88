// RAII owners for ODE objects, and ODE's process-wide and per-thread set-up.
#pragma once

#include <cstdint>
#include <memory>
#include <type_traits>

#include <ode/ode.h>
#include <ode/threading_impl.h>

namespace bipedevo {

// How many messages ODE has reported in this process (its solver's recoverable complaints), and
// one info line saying so when there were any (programs call it when they end).
[[nodiscard]] std::uint64_t ode_message_count();
void log_ode_message_count();

struct WorldDeleter {
  void operator()(dxWorld* world) const { dWorldDestroy(world); }
};
struct JointGroupDeleter {
  void operator()(dxJointGroup* group) const { dJointGroupDestroy(group); }
};
struct GeomDeleter {
  void operator()(dxGeom* geom) const { dGeomDestroy(geom); }
};

struct HeightfieldDataDeleter {
  void operator()(dxHeightfieldData* data) const { dGeomHeightfieldDataDestroy(data); }
};
struct ThreadingDeleter {
  void operator()(dxThreadingImplementation* threading) const { dThreadingFreeImplementation(threading); }
};

// Bodies and joints belong to their world and go with it.
using WorldHandle = std::unique_ptr<dxWorld, WorldDeleter>;
using JointGroupHandle = std::unique_ptr<dxJointGroup, JointGroupDeleter>;
using GeomHandle = std::unique_ptr<dxGeom, GeomDeleter>;
using HeightfieldDataHandle = std::unique_ptr<dxHeightfieldData, HeightfieldDataDeleter>;
// ODE's default stepping "threading" is one process-wide object that concurrent worlds corrupt
// (an assertion in ReleaseAJob); every world gets its own self-threaded implementation.
using ThreadingHandle = std::unique_ptr<dxThreadingImplementation, ThreadingDeleter>;

// Initialises ODE once per process (thread-safe, idempotent) and routes ODE's messages to the
// log; then allocates ODE's data for the calling thread. Call at the start of every thread that
// builds a world; BipedWorld's constructor does.
void ensure_ode_ready_for_this_thread();

}  // namespace bipedevo
