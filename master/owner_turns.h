// Owners take turns for the workers (the dispatcher's jobs: GA generations, evaluation-service
// clients): each batch goes to the next owner after the one served last, so one owner's huge job
// does not starve another's small one. One owner's jobs keep the order they were submitted in.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bipedevo {

class OwnerTurns {
 public:
  // The order in which to offer the next batch to the jobs of `owners` (one owner per job, in
  // submission order): indices into `owners`, first the owners after the one served last (by name),
  // then those before it, then that owner itself; each owner's jobs in their given order.
  [[nodiscard]] std::vector<std::size_t> order(const std::vector<std::string>& owners) const;
  // The batch just sent came from `owner`'s job.
  void served(const std::string& owner) { last_ = owner; }

 private:
  std::string last_;
};

}  // namespace bipedevo
