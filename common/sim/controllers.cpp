#include "common/sim/controllers.h"

#include <stdexcept>

#include "common/sim/body_plan.h"

namespace bipedevo {

// Kinds defined in their own files.
ControllerKind matsuoka_kind();  // common/sim/matsuoka.cpp

namespace {

// The paper's network kinds (Sec. 3, and Paul & Bongard's monolithic one): NetworkController.
ControllerKind network_kind(std::string name, std::string help, std::function<GenomeLayout(int, int)> layout) {
  return {std::move(name), std::move(help), std::move(layout),
          [](const BipedModel& model, std::span<const double> genes, Controller self) -> std::unique_ptr<CommandSource> {
            return std::make_unique<NetworkController>(model, genes, self);
          }};
}

std::vector<ControllerKind> registered() {
  std::vector<ControllerKind> kinds;
  kinds.push_back(network_kind("decoupled", "Sec. 3.1: one rhythm generator per leg, 4 inputs each, no link between them",
                               [](int pairs, int j) { return GenomeLayout{.inputs = j + 1, .outputs = j, .pairs = pairs, .leg_joints = j}; }));
  kinds.push_back(network_kind("global", "Sec. 3.2: decoupled, plus waist orientation, waist and own foot sagittal position",
                               [](int pairs, int j) { return GenomeLayout{.inputs = j + 4, .outputs = j, .pairs = pairs, .leg_joints = j}; }));
  kinds.push_back(network_kind("contralateral", "beyond the paper: decoupled, plus each leg's hidden layer fed by the other's",
                               [](int pairs, int j) {
                                 return GenomeLayout{.inputs = j + 1, .outputs = j, .contralateral = true, .pairs = pairs, .leg_joints = j};
                               }));
  kinds.push_back(network_kind("monolithic", "Paul & Bongard 2001: one network, every sensor, 3 recurrent hidden, 6 outputs",
                               [](int pairs, int j) {
                                 if (pairs != 1 || j != 3) {
                                   throw std::invalid_argument(
                                       "the monolithic controller drives the paper's biped only (one pair of legs), not " +
                                       (j == 3 ? std::to_string(pairs) + " pairs" : "legs of " + std::to_string(j) + " joints"));
                                 }
                                 return GenomeLayout{.inputs = 8, .hidden = 3, .outputs = 6, .networks = 1};
                               }));
  kinds.push_back(matsuoka_kind());
  return kinds;
}

}  // namespace

const std::vector<ControllerKind>& controller_kinds() {
  static const std::vector<ControllerKind> kinds = registered();
  return kinds;
}

const ControllerKind& kind_of(Controller controller) {
  const auto& kinds = controller_kinds();
  if (controller.id < 0 || controller.id >= static_cast<int>(kinds.size())) throw std::logic_error("unregistered controller");
  return kinds[static_cast<std::size_t>(controller.id)];
}

std::string to_string(Controller controller) { return kind_of(controller).name; }

Controller controller_from_string(const std::string& text) {
  const auto& kinds = controller_kinds();
  std::string names;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (text == kinds[i].name) return Controller{static_cast<int>(i)};
    names += (names.empty() ? "\"" : i + 1 == kinds.size() ? " or \"" : ", \"") + kinds[i].name + "\"";
  }
  throw std::invalid_argument("controller must be " + names + ", got \"" + text + "\"");
}

GenomeLayout layout_for(Controller controller, int pairs, int leg_joints) {
  if (pairs < 1 || pairs > kMaxLegs / 2) {
    throw std::invalid_argument("a body has 1 to " + std::to_string(kMaxLegs / 2) + " pairs of legs, not " +
                                std::to_string(pairs));
  }
  if (leg_joints < 1 || leg_joints > kMaxLegJoints) {
    throw std::invalid_argument("a leg has 1 to " + std::to_string(kMaxLegJoints) + " joint axes, not " +
                                std::to_string(leg_joints));
  }
  return kind_of(controller).layout(pairs, leg_joints);
}

}  // namespace bipedevo
