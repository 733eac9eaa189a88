#include "master/owner_turns.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace bipedevo {

std::vector<std::size_t> OwnerTurns::order(const std::vector<std::string>& owners) const {
  std::vector<std::size_t> order(owners.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  static constexpr int kAfter = 0, kBefore = 1, kLast = 2;
  const auto turn = [&](std::size_t job) {
    const std::string& owner = owners[job];
    return std::tie(owner > last_ ? kAfter : owner < last_ ? kBefore : kLast, owner);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return turn(a) < turn(b); });
  return order;
}

}  // namespace bipedevo
