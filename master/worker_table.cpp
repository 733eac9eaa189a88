#include "master/worker_table.h"

#include <algorithm>

#include "common/net/wire_codec.h"

namespace bipedevo {
namespace {

std::string process_of(const std::string& name) { return name.substr(0, name.rfind(':')); }

}  // namespace

std::set<std::uint64_t> WorkerTable::join(const std::string& identity, const std::string& name, std::uint32_t capacity,
                                          Clock::time_point now) {
  const bool fresh = !workers_.contains(identity);
  Worker& worker = workers_[identity];
  if (fresh) worker.joined = now;
  std::set<std::uint64_t> held = std::move(worker.leases);
  worker.leases.clear();
  worker.name = name;
  worker.capacity = capacity;
  worker.last_seen = now;
  worker.settings_sent.clear();
  mark_hungry(identity);
  return held;
}

WorkerTable::Worker* WorkerTable::find(const std::string& identity) {
  const auto it = workers_.find(identity);
  return it == workers_.end() ? nullptr : &it->second;
}

std::optional<WorkerTable::Worker> WorkerTable::remove(const std::string& identity) {
  const auto it = workers_.find(identity);
  if (it == workers_.end()) return std::nullopt;
  Worker worker = std::move(it->second);
  workers_.erase(it);
  return worker;
}

bool WorkerTable::Worker::has_settings(const std::string& id) const {
  return std::find(settings_sent.begin(), settings_sent.end(), id) != settings_sent.end();
}

void WorkerTable::Worker::sent_settings(const std::string& id) {
  if (const auto known = std::find(settings_sent.begin(), settings_sent.end(), id); known != settings_sent.end()) {
    settings_sent.erase(known);
  }
  settings_sent.push_back(id);
  if (settings_sent.size() > wire::kSettingsKept) settings_sent.pop_front();
}

void WorkerTable::mark_hungry(const std::string& identity) {
  Worker* worker = find(identity);
  if (worker == nullptr || worker->hungry || worker->free_credit() == 0) return;
  worker->hungry = true;
  hungry_.push_back(identity);
}

std::optional<std::string> WorkerTable::pop_hungry() {
  while (!hungry_.empty()) {
    std::string identity = std::move(hungry_.front());
    hungry_.pop_front();
    if (Worker* worker = find(identity)) {  // else removed meanwhile
      worker->hungry = false;
      return identity;
    }
  }
  return std::nullopt;
}

std::vector<std::string> WorkerTable::silent_since(Clock::time_point deadline) const {
  std::vector<std::string> silent;
  for (const auto& [identity, worker] : workers_) {
    if (worker.last_seen < deadline) silent.push_back(identity);
  }
  return silent;
}

std::vector<std::string> WorkerTable::identities() const {
  std::vector<std::string> out;
  out.reserve(workers_.size());
  for (const auto& [identity, worker] : workers_) out.push_back(identity);
  return out;
}

void WorkerTable::exclude(const std::string& name) { excluded_.insert(process_of(name)); }

bool WorkerTable::excluded(const std::string& name) const { return excluded_.contains(process_of(name)); }

std::uint64_t WorkerTable::in_flight() const {
  std::uint64_t total = 0;
  for (const auto& [identity, worker] : workers_) total += worker.leases.size();
  return total;
}

}  // namespace bipedevo
