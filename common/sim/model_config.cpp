#include "common/sim/model_config.h"

#include <array>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/util/digest.h"
#include "common/sim/model_config_fields.h"

namespace bipedevo {
namespace {

// Limb and waist lengths in socket radii under the "socket radii" reading.
constexpr double kLimbLengthSocketRadii = 8.0;
// Table 1's h = w = 8 ul.
constexpr double kLimbLengthTable1Ul = 8.0;

void require_ordered(const char* lo_name, double lo, const char* hi_name, double hi) {
  if (!(lo < hi)) {
    std::ostringstream out;
    out << "model setting " << lo_name << " (" << lo << ") must be below " << hi_name << " (" << hi << ")";
    throw std::invalid_argument(out.str());
  }
}

// The task's own rules: each terrain's settings belong to it, the ground must be one the feet can
// stand on, and the cut-off bounds the paper's distance alone.
void validate_task(const ModelConfig& c) {
  const ModelConfig defaults;
  const auto only_with = [&](Terrain terrain, const char* name, bool differs) {
    if (differs && c.terrain != terrain) {
      throw std::invalid_argument(std::string("model setting ") + name + " is set, but it belongs to terrain " +
                                  to_string(terrain) + " and terrain is " + to_string(c.terrain));
    }
  };
  only_with(Terrain::kSlope, "slope_deg", c.slope_deg != defaults.slope_deg);
  for (const auto& [name, differs] : {std::pair{"bump_height_ul", c.bump_height_ul != defaults.bump_height_ul},
                                      std::pair{"bump_wavelength_ul", c.bump_wavelength_ul != defaults.bump_wavelength_ul},
                                      std::pair{"bump_seed", c.bump_seed != defaults.bump_seed},
                                      std::pair{"terrain_length_ul", c.terrain_length_ul != defaults.terrain_length_ul}}) {
    only_with(Terrain::kBumps, name, differs);
  }
  for (const auto& [name, differs] : {std::pair{"step_height_ul", c.step_height_ul != defaults.step_height_ul},
                                      std::pair{"step_length_ul", c.step_length_ul != defaults.step_length_ul},
                                      std::pair{"step_count", c.step_count != defaults.step_count}}) {
    only_with(Terrain::kSteps, name, differs);
  }
  for (const auto& [name, differs] : {std::pair{"bar_height_ul", c.bar_height_ul != defaults.bar_height_ul},
                                      std::pair{"bar_depth_ul", c.bar_depth_ul != defaults.bar_depth_ul},
                                      std::pair{"bar_first_ul", c.bar_first_ul != defaults.bar_first_ul},
                                      std::pair{"bar_spacing_ul", c.bar_spacing_ul != defaults.bar_spacing_ul},
                                      std::pair{"bar_count", c.bar_count != defaults.bar_count}}) {
    only_with(Terrain::kBars, name, differs);
  }
  if (c.terrain_first_ul != defaults.terrain_first_ul && c.terrain != Terrain::kBumps && c.terrain != Terrain::kSteps) {
    throw std::invalid_argument("model setting terrain_first_ul is set, but it belongs to terrains bumps and steps and "
                                "terrain is " + to_string(c.terrain));
  }
  if (c.terrain == Terrain::kBars) {
    if (c.bar_height_ul <= 0) throw std::invalid_argument("model setting bar_height_ul must be above 0 with terrain bars");
    // Bars apart from each other, so that each is its own obstacle (and the world finds the bars
    // near a geom by their spacing alone).
    require_ordered("bar_depth_ul", c.bar_depth_ul, "bar_spacing_ul", c.bar_spacing_ul);
  }
  if (c.terrain == Terrain::kSlope) {
    // Coulomb friction holds a foot on a slope while tan(angle) <= mu; steeper, nothing stands.
    const double rise = std::tan(std::abs(c.slope_deg) * std::numbers::pi / 180);
    if (c.friction_model == FrictionModel::kApprox1 && rise > c.friction_mu) {
      std::ostringstream out;
      out << "model setting slope_deg " << c.slope_deg << " is steeper than the feet can stand on: tan(" << c.slope_deg
          << " deg) = " << rise << " is above friction_mu " << c.friction_mu << " (Coulomb friction)";
      throw std::invalid_argument(out.str());
    }
  }
  if (c.terrain == Terrain::kBumps && c.bump_wavelength_ul * 4 > c.terrain_length_ul) {
    require_ordered("bump_wavelength_ul x 4", c.bump_wavelength_ul * 4, "terrain_length_ul", c.terrain_length_ul);
  }
  if (!c.distance_fitness() && (c.evaluation_cutoff_factor > 0 || c.evaluation_cutoff_speed_ul_per_step > 0)) {
    throw std::invalid_argument(
        "model setting fitness " + to_string(c.fitness) +
        " (or a weighted fitness term) cannot be used with the cut-off (evaluation_cutoff_factor): it bounds the "
        "distance alone");
  }
}

}  // namespace

double BodyAndWorld::limb_length_ul() const {
  return limb_reading == LimbReading::kTable1 ? kLimbLengthTable1Ul : kLimbLengthSocketRadii * socket_radius_ul;
}

double BodyAndWorld::waist_width_ul() const { return limb_length_ul(); }

void ModelConfig::validate() const {
  visit_model_fields(*this, [](const char* name, const auto& value, const char*, const auto& range) {
    require_in("model setting ", name, value, range);
  });
  require_ordered("limb_radius_min_ul", limb_radius_min_ul, "limb_radius_max_ul", limb_radius_max_ul + 1e-12);
  require_ordered("limb_mass_min_um", limb_mass_min_um, "limb_mass_max_um", limb_mass_max_um + 1e-12);
  require_ordered("knee_min_rad", knee_min_rad, "knee_max_rad", knee_max_rad);
  require_ordered("hip_pitch_min_rad", hip_pitch_min_rad, "hip_pitch_max_rad", hip_pitch_max_rad);
  require_ordered("hip_roll_min_rad", hip_roll_min_rad, "hip_roll_max_rad", hip_roll_max_rad);
  validate_task(*this);
  if (evaluation_push_steps > evaluation_push_interval_steps / 2) {
    throw std::invalid_argument("model setting evaluation_push_steps (" + std::to_string(evaluation_push_steps) +
                                ") must be at most half of evaluation_push_interval_steps (" +
                                std::to_string(evaluation_push_interval_steps) + "): a push ends within its interval");
  }
  if (!noisy_evaluation() && evaluation_clean_trials > 0) {
    throw std::invalid_argument("model setting evaluation_clean_trials (" + std::to_string(evaluation_clean_trials) +
                                ") needs evaluation_noise_force, evaluation_push_force or evaluation_friction_spread: "
                                "without them every walk is clean");
  }
  if (evaluation_trials_fitness == TrialsFitness::kWorst &&
      (evaluation_cutoff_factor > 0 || evaluation_cutoff_speed_ul_per_step > 0)) {
    throw std::invalid_argument(
        "model setting evaluation_trials_fitness worst cannot be used with the cut-off (evaluation_cutoff_factor, "
        "evaluation_cutoff_speed_ul_per_step): its bound is on the walks' mean");
  }
  if (constraint_defaults == ConstraintDefaults::kMathEngine) {
    const ModelConfig defaults;
    for (const auto& [name, value, fallback] : {std::tuple{"world_erp", world_erp, defaults.world_erp},
                                                std::tuple{"world_cfm", world_cfm, defaults.world_cfm},
                                                std::tuple{"contact_soft_erp", contact_soft_erp, defaults.contact_soft_erp},
                                                std::tuple{"contact_soft_cfm", contact_soft_cfm, defaults.contact_soft_cfm}}) {
      if (value != fallback) {
        throw std::invalid_argument(std::string("model setting ") + name +
                                    " cannot be set with constraint_defaults mathengine, which sets it");
      }
    }
  }
  if (noisy_evaluation() && evaluation_clean_trials >= evaluation_noise_trials) {
    throw std::invalid_argument("model setting evaluation_clean_trials (" + std::to_string(evaluation_clean_trials) +
                                ") must be below evaluation_noise_trials (" + std::to_string(evaluation_noise_trials) +
                                "): at least one walk under the noise");
  }
}

void to_json(nlohmann::json& j, const ModelConfig& config) {
  j = nlohmann::json::object();
  visit_model_fields(config, [&](const char* name, const auto& value, const char*, const auto&) {
    j[name] = field_to_json(value);
  });
}

void from_json(const nlohmann::json& j, ModelConfig& config) {
  if (!j.is_object()) throw std::invalid_argument("model settings must be a JSON object, got " + j.dump());
  std::set<std::string> known;
  visit_model_fields(config, [&](const char* name, auto& value, const char*, const auto&) {
    known.insert(name);
    if (auto it = j.find(name); it != j.end()) field_from_json(*it, "model setting ", name, value);
  });
  for (const auto& [key, value] : j.items()) {
    if (!known.contains(key)) throw std::invalid_argument("unknown model setting \"" + key + "\"");
  }
}

std::string settings_fingerprint(const ModelConfig& config) {
  // Over the canonical JSON text (keys sorted, doubles printed round-trip exact) of the settings
  // that differ from the defaults: a parameter added later at a default that keeps the old
  // behaviour leaves every earlier fingerprint, and so every earlier run's resume, as it was.
  const ModelConfig defaults;
  const nlohmann::json all = config, reference = defaults;
  nlohmann::json changed = nlohmann::json::object();
  for (const auto& [key, value] : all.items()) {
    if (value != reference.at(key)) changed[key] = value;
  }
  return digest_hex(changed.dump());
}

namespace {

// Each enum setting's names, in one table per type, for both directions.
template <typename E, std::size_t N = 2>
struct Choices {
  const char* setting;
  std::array<std::pair<E, const char*>, N> names;
};
constexpr Choices<LimbReading> kLimbReadings{
    "limb_reading", {{{LimbReading::kSocketRadii, "socket_radii"}, {LimbReading::kTable1, "table1"}}}};
constexpr Choices<DistanceMeasure> kDistances{
    "distance", {{{DistanceMeasure::kCentreOfMass, "com"}, {DistanceMeasure::kWaist, "waist"}}}};
constexpr Choices<Solver> kSolvers{"solver", {{{Solver::kStep, "step"}, {Solver::kQuickStep, "quickstep"}}}};
constexpr Choices<FrictionModel> kFrictionModels{
    "friction_model", {{{FrictionModel::kApprox1, "approx1"}, {FrictionModel::kPyramid, "pyramid"}}}};
constexpr Choices<ConstraintDefaults> kConstraintDefaults{
    "constraint_defaults", {{{ConstraintDefaults::kOde, "ode"}, {ConstraintDefaults::kMathEngine, "mathengine"}}}};
constexpr Choices<Actuator> kActuators{
    "actuator", {{{Actuator::kVelocityMotor, "velocity_motor"}, {Actuator::kCompliantMotor, "compliant_motor"}}}};
constexpr Choices<HeadingInput> kHeadingInputs{
    "heading_input", {{{HeadingInput::kMagnitude, "magnitude"}, {HeadingInput::kMirrored, "mirrored"}}}};
constexpr Choices<PositionFrame> kPositionFrames{
    "global_position_frame", {{{PositionFrame::kWorld, "world"}, {PositionFrame::kBody, "body"}}}};
constexpr Choices<TrialsFitness> kTrialsFitnesses{
    "evaluation_trials_fitness", {{{TrialsFitness::kMean, "mean"}, {TrialsFitness::kWorst, "worst"}}}};
constexpr Choices<FitnessMeasure, 3> kFitnessMeasures{
    "fitness", {{{FitnessMeasure::kDistance, "distance"}, {FitnessMeasure::kSpeed, "speed"},
                 {FitnessMeasure::kDistancePerEnergy, "distance_per_energy"}}}};
constexpr Choices<Terrain, 5> kTerrains{
    "terrain", {{{Terrain::kFlat, "flat"}, {Terrain::kSlope, "slope"}, {Terrain::kBumps, "bumps"},
                 {Terrain::kSteps, "steps"}, {Terrain::kBars, "bars"}}}};

template <typename E, std::size_t N>
std::string name_of(const Choices<E, N>& choices, E value) {
  for (const auto& [e, name] : choices.names) {
    if (e == value) return name;
  }
  throw std::logic_error(std::string("unnamed ") + choices.setting + " value");
}

template <typename E, std::size_t N>
void parse_choice(const Choices<E, N>& choices, const std::string& text, E& value) {
  std::string names;
  for (const auto& [e, name] : choices.names) {
    if (text == name) {
      value = e;
      return;
    }
    names += names.empty() ? name : std::string(" or ") + name;
  }
  throw std::invalid_argument(std::string(choices.setting) + " must be " + names + ", got \"" + text + "\"");
}

}  // namespace

std::string to_string(LimbReading reading) { return name_of(kLimbReadings, reading); }
std::string to_string(DistanceMeasure measure) { return name_of(kDistances, measure); }
std::string to_string(Solver solver) { return name_of(kSolvers, solver); }
std::string to_string(FrictionModel model) { return name_of(kFrictionModels, model); }
ConstraintSoftness constraint_softness(const ModelConfig& c) {
  if (c.constraint_defaults == ConstraintDefaults::kOde) {
    return {c.world_erp, c.world_cfm, c.contact_soft_erp, c.contact_soft_cfm};
  }
  // Kea adds epsilon (an inverse mass, hence its 1 / massScale) to the diagonal of J M^-1 J' in the
  // system it solves for impulses; ODE adds CFM / h in the system it solves for forces, so CFM =
  // epsilon x h (docs/MODEL.md, "The paper's simulator's defaults").
  const double cfm = kMathEngineEpsilon / kMathEngineMassScaleUm * c.time_step_s;
  return {kMathEngineGamma, cfm, kMathEngineGamma, cfm};
}

std::string to_string(ConstraintDefaults defaults) { return name_of(kConstraintDefaults, defaults); }
std::string to_string(Actuator actuator) { return name_of(kActuators, actuator); }
std::string to_string(HeadingInput input) { return name_of(kHeadingInputs, input); }
std::string to_string(PositionFrame frame) { return name_of(kPositionFrames, frame); }
std::string to_string(TrialsFitness fitness) { return name_of(kTrialsFitnesses, fitness); }
std::string to_string(FitnessMeasure measure) { return name_of(kFitnessMeasures, measure); }
std::string to_string(Terrain terrain) { return name_of(kTerrains, terrain); }

void from_string(const std::string& text, LimbReading& reading) { parse_choice(kLimbReadings, text, reading); }
void from_string(const std::string& text, DistanceMeasure& measure) { parse_choice(kDistances, text, measure); }
void from_string(const std::string& text, Solver& solver) { parse_choice(kSolvers, text, solver); }
void from_string(const std::string& text, FrictionModel& model) { parse_choice(kFrictionModels, text, model); }
void from_string(const std::string& text, ConstraintDefaults& defaults) {
  parse_choice(kConstraintDefaults, text, defaults);
}
void from_string(const std::string& text, Actuator& actuator) { parse_choice(kActuators, text, actuator); }
void from_string(const std::string& text, HeadingInput& input) { parse_choice(kHeadingInputs, text, input); }
void from_string(const std::string& text, PositionFrame& frame) { parse_choice(kPositionFrames, text, frame); }
void from_string(const std::string& text, TrialsFitness& fitness) { parse_choice(kTrialsFitnesses, text, fitness); }
void from_string(const std::string& text, FitnessMeasure& measure) { parse_choice(kFitnessMeasures, text, measure); }
void from_string(const std::string& text, Terrain& terrain) { parse_choice(kTerrains, text, terrain); }

}  // namespace bipedevo
