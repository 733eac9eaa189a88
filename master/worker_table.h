// Who is connected to the dispatcher: each worker's name, credit (capacity and leases), and when
// it was last heard from; the round-robin queue of workers with free credit; the excluded. No
// sockets: the dispatcher tells it what it hears.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace bipedevo {

class WorkerTable {
 public:
  using Clock = std::chrono::steady_clock;
  struct Worker {
    std::string name;
    std::uint32_t capacity = 1;
    std::set<std::uint64_t> leases;  // genome ids in flight
    Clock::time_point last_seen;
    int refused_results = 0;
    // The settings texts this connection was sent, oldest first: the worker keeps the last
    // wire::kSettingsKept of them by digest, so the master names the ones it has.
    std::deque<std::string> settings_sent;
    bool hungry = false;         // in the queue of workers with free credit
    std::uint32_t threads = 0;           // as its hello said
    std::uint64_t results = 0;           // valid results it returned
    Clock::time_point joined;            // its first hello on this connection
    [[nodiscard]] bool has_settings(const std::string& id) const;
    void sent_settings(const std::string& id);
    [[nodiscard]] std::size_t free_credit() const { return capacity > leases.size() ? capacity - leases.size() : 0; }
  };

  // A hello: a new worker, or a known connection that restarted its work. Returns the leases the
  // connection held before (to re-queue: the worker no longer has them).
  std::set<std::uint64_t> join(const std::string& identity, const std::string& name, std::uint32_t capacity,
                               Clock::time_point now);
  [[nodiscard]] Worker* find(const std::string& identity);
  // Removes the worker and returns what it was (its leases are to be re-queued).
  std::optional<Worker> remove(const std::string& identity);
  // Queues the worker for more work if it has free credit and is not queued yet.
  void mark_hungry(const std::string& identity);
  // The next worker with free credit, round-robin; it leaves the queue.
  std::optional<std::string> pop_hungry();
  [[nodiscard]] bool any_hungry() const { return !hungry_.empty(); }

  // Workers not heard from since `deadline`.
  [[nodiscard]] std::vector<std::string> silent_since(Clock::time_point deadline) const;
  [[nodiscard]] std::vector<std::string> identities() const;

  // A worker proven to return wrong results is excluded by host and process (its name less the
  // connection counter), so that it cannot come back through a reconnection.
  void exclude(const std::string& name);
  [[nodiscard]] bool excluded(const std::string& name) const;

  [[nodiscard]] std::size_t size() const { return workers_.size(); }
  // Every connected worker, by connection identity.
  [[nodiscard]] const std::map<std::string, Worker>& all() const { return workers_; }
  [[nodiscard]] bool empty() const { return workers_.empty(); }
  [[nodiscard]] std::uint64_t in_flight() const;

 private:
  std::map<std::string, Worker> workers_;
  std::deque<std::string> hungry_;
  std::set<std::string> excluded_;
};

}  // namespace bipedevo
