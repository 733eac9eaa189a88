#include "master/owner_turns.h"

#include <algorithm>

namespace bipedevo {

void OwnerTurns::remove(const std::string& owner, std::uint64_t job) {
  const auto it = jobs_.find(owner);
  if (it == jobs_.end()) return;
  std::erase(it->second, job);
  if (it->second.empty()) jobs_.erase(it);
}

std::vector<std::uint64_t> OwnerTurns::order() const {
  std::vector<std::uint64_t> jobs;
  offer([&](std::uint64_t job) {
    jobs.push_back(job);
    return false;
  });
  return jobs;
}

}  // namespace bipedevo
