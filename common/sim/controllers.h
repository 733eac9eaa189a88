// The registry of controller kinds: each kind is its name, what it is, its genome layout on a body
// and the command source it builds from a genome. A genome file, a request and the master name a
// kind; everything else asks the registry (docs/EXTENDING.md, "A controller").
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/sim/evaluation.h"
#include "common/sim/genome.h"

namespace bipedevo {

struct ControllerKind {
  std::string name;
  std::string help;
  // Its genome layout on a body of `pairs` pairs of legs of `leg_joints` joint axes each; throws
  // std::invalid_argument naming why it cannot drive such a body.
  std::function<GenomeLayout(int pairs, int leg_joints)> layout;
  // What drives the joints in one evaluation of `genes` (of layout(model's pairs)'s length) on `model`.
  std::function<std::unique_ptr<CommandSource>(const BipedModel& model, std::span<const double> genes,
                                               Controller self)>
      make;
};

// Every registered kind; Controller{i} is the i-th.
[[nodiscard]] const std::vector<ControllerKind>& controller_kinds();
[[nodiscard]] const ControllerKind& kind_of(Controller controller);

}  // namespace bipedevo
