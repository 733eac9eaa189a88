// Owners take turns for the workers (the dispatcher's jobs: GA generations, islands, evaluation-
// service clients): each batch goes to the next owner after the one served last, so one owner's
// huge job does not starve another's small one. One owner's jobs keep the order they were
// submitted in. The jobs are kept by owner as they come and go, so a turn costs a lookup, not a
// sort of every open job's owner.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace bipedevo {

class OwnerTurns {
 public:
  // A job opened (in submission order) or closed.
  void add(const std::string& owner, std::uint64_t job) { jobs_[owner].push_back(job); }
  void remove(const std::string& owner, std::uint64_t job);
  // The batch just sent came from `owner`'s job.
  void served(const std::string& owner) { last_ = owner; }

  // Offers the next batch to the jobs in turn: first the owners after the one served last (by
  // name), then those before it, then that owner itself; each owner's jobs in their order.
  // Calls take(job) until it returns true; returns whether one did.
  template <typename Take>
  bool offer(Take&& take) const {
    const auto taken = [&](const std::vector<std::uint64_t>& jobs) { return std::ranges::any_of(jobs, take); };
    const auto first = jobs_.upper_bound(last_);
    const auto own = jobs_.find(last_);
    for (auto it = first; it != jobs_.end(); ++it) {
      if (taken(it->second)) return true;
    }
    for (auto it = jobs_.begin(); it != first; ++it) {
      if (it != own && taken(it->second)) return true;
    }
    return own != jobs_.end() && taken(own->second);
  }
  // The turn order as a list (what offer() visits, for tests).
  [[nodiscard]] std::vector<std::uint64_t> order() const;

 private:
  std::map<std::string, std::vector<std::uint64_t>> jobs_;
  std::string last_;
};

}  // namespace bipedevo
