#include "common/sim/urdf_body.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <nlohmann/json.hpp>

#include "common/sim/urdf_frames.h"
#include "common/util/digest.h"

namespace bipedevo {
namespace {

std::string number(double v) { return fmt::format("{:.17g}", v); }
std::string triple(const Vec3& v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

// -------------------------------------------------------------------------------------------
// Writing

void write_shape(std::ostringstream& out, const PlanShape& s) {
  out << "    <collision>\n      <origin xyz=\"" << triple(s.origin) << "\"";
  if (s.rpy) out << " rpy=\"" << triple(*s.rpy) << "\"";
  out << "/>\n      <geometry>";
  switch (s.kind) {
    case PlanShape::Kind::kSphere: out << "<sphere radius=\"" << number(s.radius) << "\"/>"; break;
    case PlanShape::Kind::kCylinder:
      out << "<cylinder radius=\"" << number(s.radius) << "\" length=\"" << number(s.length) << "\"/>";
      break;
    case PlanShape::Kind::kBox: out << "<box size=\"" << triple(s.sides) << "\"/>"; break;
  }
  out << "</geometry>\n    </collision>\n";
}

// A revolute joint, or a continuous one (no stops: no lower and upper).
void write_revolute(std::ostringstream& out, const std::string& name, const std::string& parent,
                    const std::string& child, const Vec3& origin, const Vec3& axis, const JointRange& range,
                    bool continuous, double speed, double torque) {
  // velocity 0: no speed limit, the paper's motor (Eq. 1).
  out << "  <joint name=\"" << name << "\" type=\"" << (continuous ? "continuous" : "revolute") << "\">\n    <parent link=\""
      << parent << "\"/>\n    <child link=\"" << child << "\"/>\n    <origin xyz=\"" << triple(origin) << "\"/>\n    <axis xyz=\""
      << triple(axis) << "\"/>\n    <limit ";
  if (!continuous) out << "lower=\"" << number(range.min_rad) << "\" upper=\"" << number(range.max_rad) << "\" ";
  out << "effort=\"" << number(torque) << "\" velocity=\"" << number(speed) << "\"/>\n  </joint>\n";
}

void write_body(std::ostringstream& out, const PlanBody& b) {
  const auto& i = b.mass.inertia;
  out << "  <link name=\"" << b.name << "\">\n    <inertial>\n      <origin xyz=\"" << triple(b.centre_of_mass)
      << "\"/>\n      <mass value=\"" << number(b.mass.mass) << "\"/>\n      <inertia ixx=\"" << number(i[0])
      << "\" iyy=\"" << number(i[1]) << "\" izz=\"" << number(i[2]) << "\" ixy=\"" << number(i[3]) << "\" ixz=\""
      << number(i[4]) << "\" iyz=\"" << number(i[5]) << "\"/>\n    </inertial>\n";
  std::size_t k = 0;
  for (; k < b.shapes.size() && b.shapes[k].link == b.name; ++k) write_shape(out, b.shapes[k]);
  out << "  </link>\n";
  // The links fixed to this one, each with its shapes (contiguous, after the body's own).
  std::set<std::string> written;
  while (k < b.shapes.size()) {
    const PlanShape& first = b.shapes[k];
    if (first.link == b.name || written.contains(first.link)) {
      throw std::invalid_argument("body link '" + b.name + "': its shapes must come link by link, its own first");
    }
    written.insert(first.link);
    out << "  <joint name=\"" << first.link << "_fixed\" type=\"fixed\">\n    <parent link=\"" << b.name
        << "\"/>\n    <child link=\"" << first.link << "\"/>\n    <origin xyz=\"" << triple(first.link_offset)
        << "\"/>\n  </joint>\n  <link name=\"" << first.link << "\">\n";
    for (; k < b.shapes.size() && b.shapes[k].link == first.link; ++k) {
      if (!(b.shapes[k].link_offset == first.link_offset)) {
        throw std::invalid_argument("link '" + first.link + "': its shapes disagree on where the link is");
      }
      write_shape(out, b.shapes[k]);
    }
    out << "  </link>\n";
  }
}

// -------------------------------------------------------------------------------------------
// Reading

// liburdfdom reports through console_bridge: its messages are kept for the error.
class Messages final : public console_bridge::OutputHandler {
 public:
  Messages() { console_bridge::useOutputHandler(this); }
  ~Messages() override { console_bridge::restorePreviousOutputHandler(); }
  Messages(const Messages&) = delete;
  Messages& operator=(const Messages&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) text_ += (text_.empty() ? "" : "; ") + text;
  }
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// How far a shape reaches below its centre, turned by its rpy (bodies start unturned).
double depth_below_centre(const PlanShape& shape) {
  urdf::Rotation r;
  if (shape.rpy) r.setFromRPY(shape.rpy->x, shape.rpy->y, shape.rpy->z);
  // The world z axis in the shape's frame: the last row of its rotation matrix.
  const double zx = 2 * (r.x * r.z - r.w * r.y), zy = 2 * (r.y * r.z + r.w * r.x), zz = 1 - 2 * (r.x * r.x + r.y * r.y);
  switch (shape.kind) {
    case PlanShape::Kind::kSphere: return shape.radius;
    case PlanShape::Kind::kBox:
      return (std::abs(zx) * shape.sides.x + std::abs(zy) * shape.sides.y + std::abs(zz) * shape.sides.z) / 2;
    case PlanShape::Kind::kCylinder:
      return std::abs(zz) * shape.length / 2 + shape.radius * std::sqrt(std::max(0.0, 1 - zz * zz));
  }
  return 0;
}

class Reader {
 public:
  Reader(const std::string& text, std::string source, std::vector<std::string> feet)
      : source_(std::move(source)), named_feet_(std::move(feet)) {
    // The document as XML first: its errors with their line, and the <bipedevo> element and the
    // collisions' rpy text, which liburdfdom does not keep (it keeps a normalised quaternion).
    xml_.Parse(text.c_str());
    if (xml_.Error()) {
      fail(fmt::format("not XML: {} (line {}, column {})", xml_.ErrorDesc(), xml_.ErrorRow(), xml_.ErrorCol()));
    }
    const Messages messages;
    try {
      model_ = urdf::parseURDF(text);
    } catch (const std::exception& error) {
      fail(std::string("not a URDF robot: ") + error.what());
    }
    if (!model_) fail("not a URDF robot: " + (messages.text().empty() ? "liburdfdom refused it" : messages.text()));
  }

  BodyPlan read() {
    BodyPlan plan{.name = model_->getName()};
    // Where it starts and its feet, as a <bipedevo> element names them; what it does not name is
    // found: the feet from the tree (found_feet), the start from the feet (on_the_ground).
    const TiXmlElement* section = xml_.RootElement()->FirstChildElement("bipedevo");
    const TiXmlElement* start = section != nullptr ? section->FirstChildElement("start") : nullptr;
    if (start != nullptr && start->Attribute("xyz") == nullptr) fail("<bipedevo><start> has no xyz=\"...\"");
    const Vec3 trunk_frame = start != nullptr ? parse_vector(start->Attribute("xyz"), "<bipedevo><start xyz>") : Vec3{};
    urdf_angles_ = joint_angles(section);
    plan.urdf_joint_angles = urdf_angles_;
    check_tree();
    find_turns(model_->getRoot(), urdf::Rotation());
    const std::vector<Foot> order = feet_in_order(section);
    reach_the_ground(order);
    // The trunk: the root link, or, when the root is a massless frame with no shape fixed to one
    // link (a ROS robot's base / base_link), that link, its frame placed by the fixed joint.
    urdf::LinkConstSharedPtr root = model_->getRoot();
    Vec3 root_frame = trunk_frame;
    if (massless_frame(root)) {
      const urdf::JointConstSharedPtr fixed = root->child_joints.front();
      used_links_.insert(root->name);
      root_frame = trunk_frame + origin(fixed);
      root = model_->getLink(fixed->child_link_name);
    }
    std::vector<std::vector<urdf::JointConstSharedPtr>> paths;
    for (const Foot& limb : order) paths.push_back(path_of(limb, root));
    lock_the_rest();
    add_body(plan, root, root_frame);
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (paths[k].size() == 3) {
        add_leg(plan, order[k], root);
      } else {
        add_chain(plan, order[k], paths[k]);
      }
    }
    std::vector<urdf::LinkSharedPtr> links;
    model_->getLinks(links);
    for (const auto& link : links) {
      if (!used_links_.contains(link->name)) fail("link '" + link->name + "' is not part of the topology (a trunk and the legs of the feet named)");
    }
    set_efforts(plan);
    if (start == nullptr) on_the_ground(plan);
    try {
      plan.validate();
    } catch (const std::invalid_argument& error) {
      fail(error.what());
    }
    return plan;
  }

 private:
  // A foot: its pair ("" for one pair), its side (0 left, 1 right) and its link.
  struct Foot {
    std::string pair;
    int side = 0;
    std::string link;
  };

  // liburdfdom keeps the last of a link's parent joints: a loop is found here.
  void check_tree() const {
    std::map<std::string, std::string> parent_joint;
    for (const auto& [name, joint] : model_->joints_) {
      const auto [seen, first] = parent_joint.emplace(joint->child_link_name, name);
      if (!first) {
        fail("link '" + joint->child_link_name + "' is the child of two joints ('" + seen->second + "', '" + name +
             "'): a loop in the kinematic tree");
      }
    }
  }

  // The feet (named by --feet, by the <bipedevo> element, or found), grouped into pairs in the order
  // the pairs first appear, each pair left then right.
  std::vector<Foot> feet_in_order(const TiXmlElement* section) const {
    std::vector<std::string> pairs;
    std::map<std::pair<std::string, int>, std::string> feet;  // (pair, side) -> link
    const TiXmlElement* first_foot = section != nullptr ? section->FirstChildElement("foot") : nullptr;
    if (!named_feet_.empty()) {
      paired(named_feet_, "--feet names " + std::to_string(named_feet_.size()), pairs, feet);
      first_foot = nullptr;
    } else if (first_foot == nullptr) {
      found_feet(pairs, feet);
    }
    for (const TiXmlElement* f = first_foot; f != nullptr; f = f->NextSiblingElement("foot")) {
      const char* side = f->Attribute("side");
      const char* link = f->Attribute("link");
      const char* pair_attribute = f->Attribute("pair");
      const std::string pair = pair_attribute != nullptr ? pair_attribute : "";
      if (side == nullptr || link == nullptr || (std::string(side) != "left" && std::string(side) != "right")) {
        fail("a <bipedevo><foot> needs side=\"left\" or \"right\" and link=\"...\" (and pair=\"...\" beyond one pair)");
      }
      const std::string named = (pair.empty() ? "" : pair + " ") + side;
      if (!model_->getLink(link)) fail("the " + named + " foot names a link that is not there: '" + link + "'");
      if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) pairs.push_back(pair);
      if (!feet.emplace(std::pair{pair, std::string(side) == "left" ? 0 : 1}, link).second) fail("two " + named + " feet");
    }
    if (static_cast<int>(feet.size()) > kMaxLegs) fail("more than " + std::to_string(kMaxLegs) + " feet");
    std::vector<Foot> order;
    for (const std::string& pair : pairs) {
      for (int side = 0; side < 2; ++side) {
        const auto foot = feet.find({pair, side});
        if (foot == feet.end()) {
          fail("<bipedevo> must name a left and a right foot" + (pair.empty() ? std::string() : " of pair '" + pair + "'") +
               " (<foot side=... link=.../>)");
        }
        order.push_back({pair, side, foot->second});
      }
    }
    return order;
  }

  // The moving joints from the trunk ROOT to a foot's body (the link the foot is fixed to), each
  // joint's parent a body's own link. Every joint on it is marked as a leg's: a joint on two legs'
  // paths (two feet on one limb) is refused, naming it.
  std::vector<urdf::JointConstSharedPtr> path_of(const Foot& limb, const urdf::LinkConstSharedPtr& root) {
    std::vector<urdf::JointConstSharedPtr> path;
    urdf::LinkConstSharedPtr link = model_->getLink(limb.link);
    while (link != root) {
      while (link->parent_joint && link->parent_joint->type == urdf::Joint::FIXED && link->getParent() != root) {
        if (!path.empty()) {
          fail("joint '" + path.back()->name + "' of the leg of foot '" + limb.link +
               "' hangs from a link fixed to another, not from a body's own link");
        }
        link = link->getParent();
      }
      if (!link->parent_joint || link->parent_joint->type == urdf::Joint::FIXED) {
        fail("foot '" + limb.link + "' is not on a limb that moves from the trunk '" + root->name + "'");
      }
      path.push_back(revolute(link->parent_joint, "the leg of foot '" + limb.link + "'"));
      link = link->getParent();
    }
    std::reverse(path.begin(), path.end());
    if (path.empty() || static_cast<int>(path.size()) > kMaxLegJoints) {
      fail("the leg of foot '" + limb.link + "' has " + std::to_string(path.size()) + " joints (1 to " +
           std::to_string(kMaxLegJoints) + " are read)");
    }
    for (const auto& joint : path) {
      if (!on_legs_.insert(joint->name).second) {
        fail("joint '" + joint->name + "' is on two feet's legs (each foot needs a limb of its own from the trunk)");
      }
    }
    return path;
  }

  // Every moving joint on no leg (an arm's, a spine's, a head's) is held where the joints start: at
  // 0, which must be within its limits. Its child then joins its parent's body as a fixed link's does.
  void lock_the_rest() {
    for (const auto& [name, joint] : model_->joints_) {
      if (joint->type == urdf::Joint::FIXED || on_legs_.contains(name)) continue;
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS &&
          joint->type != urdf::Joint::PRISMATIC) {
        fail("joint '" + name + "' is on no leg and of a type that cannot be held (revolute, continuous and prismatic can)");
      }
      if (joint->type != urdf::Joint::CONTINUOUS && joint->limits &&
          !(joint->limits->lower <= 0 && 0 <= joint->limits->upper)) {
        fail("joint '" + name + "' is on no leg: it is held at 0, which is outside its limits");
      }
      locked_.insert(name);
    }
  }

  // A leg of other than three joints: a hinge per joint, each child link a body (with mass).
  void add_chain(BodyPlan& plan, const Foot& limb, const std::vector<urdf::JointConstSharedPtr>& path) {
    PlanLeg& leg = plan.legs.emplace_back();
    leg.side = limb.side;
    leg.pair = limb.pair;
    int parent = 0;
    for (const auto& joint : path) {
      const int child = add_body(plan, model_->getLink(joint->child_link_name), plan.body(parent).frame + origin(joint));
      leg.chain.push_back(static_cast<int>(plan.joints.size()));
      plan.joints.push_back({.kind = PlanJoint::Kind::kHinge, .name = joint->name, .parent = parent, .child = child,
                             .origin = origin(joint), .axis1 = axis(joint), .range1 = range(joint),
                             .speed1 = joint->limits->velocity, .start1 = start_angle(joint),
                             .continuous1 = continuous(joint)});
      parent = child;
    }
    leg.lower = parent;
    leg.hip = leg.chain.front();
    // The knee: the joint nearest halfway from the first joint down to the foot's link.
    const double top = plan.body(plan.joints[static_cast<std::size_t>(leg.hip)].child).frame.z;
    const double halfway = (top + plan.body(leg.lower).frame.z) / 2;
    leg.knee = leg.hip;
    for (int j : leg.chain) {
      const auto height = [&](int k) { return plan.body(plan.joints[static_cast<std::size_t>(k)].child).frame.z; };
      if (std::abs(height(j) - halfway) < std::abs(height(leg.knee) - halfway)) leg.knee = j;
    }
    leg.upper = plan.joints[static_cast<std::size_t>(leg.knee)].parent;
    set_foot(plan, leg, model_->getLink(limb.link));
  }

  void set_foot(BodyPlan& plan, PlanLeg& leg, const urdf::LinkConstSharedPtr& foot) const {
    if (foot->collision_array.size() != 1) fail("the " + leg.name() + " foot '" + foot->name + "' must have one collision shape");
    const auto& shapes = plan.body(leg.lower).shapes;
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      if (shapes[k].link == foot->name) leg.foot_shape = static_cast<int>(k);
    }
  }

  // One leg of three joints, from its foot up to the trunk: its bodies and joints added to the plan.
  void add_leg(BodyPlan& plan, const Foot& limb, const urdf::LinkConstSharedPtr& root) {
    PlanLeg& leg = plan.legs.emplace_back();
    leg.side = limb.side;
    leg.pair = limb.pair;
    const std::string side = leg.name();
    // From the foot up to the trunk.
    const urdf::LinkConstSharedPtr foot = model_->getLink(limb.link);
    urdf::LinkConstSharedPtr lower = foot;
    while (lower->parent_joint && lower->parent_joint->type == urdf::Joint::FIXED) lower = lower->getParent();
    const urdf::JointConstSharedPtr knee = revolute(lower->parent_joint, "the knee above the foot");
    const urdf::LinkConstSharedPtr upper = lower->getParent();
    const urdf::JointConstSharedPtr pitch = revolute(upper->parent_joint, "the hip pitch above the knee");
    const urdf::LinkConstSharedPtr between = upper->getParent();
    const urdf::JointConstSharedPtr roll = revolute(between->parent_joint, "the hip roll above the hip pitch");
    if (between->getParent() != root) fail("the " + side + " leg's hip roll '" + roll->name + "' is not on the trunk");
    // A link between the hip's joints with a mass or a shape (a real robot's hip link) is a body,
    // the hip two hinges; one with neither is the paper's universal joint.
    const bool split = (between->inertial && between->inertial->mass != 0) || !between->collision_array.empty();
    if (split ? moving_children(between).size() != 1 : between->child_joints.size() != 1) {
      fail("link '" + between->name + "' between the hip's two joints must have no other moving child" +
           (split ? "" : " (and, with no mass, no child at all)"));
    }
    if (!split && !(vec(pitch->parent_to_joint_origin_transform.position) == Vec3{})) {
      fail("joint '" + pitch->name + "': the hip's two joints must share their origin (one universal joint), "
           "or the link between them must have a mass (two hinges)");
    }
    if (moving_children(upper).size() != 1) fail("link '" + upper->name + "' must have one moving child (the knee)");
    if (!moving_children(lower).empty()) fail("link '" + lower->name + "' below the knee must have no moving children");

    const Vec3 hip_frame = plan.bodies[0].frame + origin(roll);
    if (split) leg.hip_link = add_body(plan, between, hip_frame);
    leg.upper = add_body(plan, upper, hip_frame + origin(pitch));
    leg.lower = add_body(plan, lower, plan.bodies.back().frame + origin(knee));
    leg.hip = static_cast<int>(plan.joints.size());
    if (split) {
      plan.joints.push_back({.kind = PlanJoint::Kind::kHinge, .name = roll->name, .parent = 0, .child = leg.hip_link,
                             .origin = origin(roll), .axis1 = axis(roll), .range1 = range(roll),
                             .speed1 = roll->limits->velocity, .start1 = start_angle(roll),
                             .continuous1 = continuous(roll)});
      leg.hip_pitch = static_cast<int>(plan.joints.size());
      plan.joints.push_back({.kind = PlanJoint::Kind::kHinge, .name = pitch->name, .parent = leg.hip_link,
                             .child = leg.upper, .origin = origin(pitch), .axis1 = axis(pitch),
                             .range1 = range(pitch), .speed1 = pitch->limits->velocity, .start1 = start_angle(pitch),
                             .continuous1 = continuous(pitch)});
    } else {
      plan.joints.push_back({.kind = PlanJoint::Kind::kUniversal, .name = roll->name, .name2 = pitch->name,
                             .between = between->name, .parent = 0, .child = leg.upper, .origin = origin(roll),
                             .axis1 = axis(roll), .axis2 = axis(pitch), .range1 = range(roll),
                             .range2 = range(pitch), .speed1 = roll->limits->velocity,
                             .speed2 = pitch->limits->velocity, .start1 = start_angle(roll), .start2 = start_angle(pitch),
                             .continuous1 = continuous(roll), .continuous2 = continuous(pitch)});
    }
    leg.knee = static_cast<int>(plan.joints.size());
    plan.joints.push_back({.kind = PlanJoint::Kind::kHinge, .name = knee->name, .parent = leg.upper,
                           .child = leg.lower, .origin = origin(knee), .axis1 = axis(knee),
                           .range1 = range(knee), .speed1 = knee->limits->velocity, .start1 = start_angle(knee),
                           .continuous1 = continuous(knee)});
    leg.chain = split ? std::vector<int>{leg.hip, leg.hip_pitch, leg.knee} : std::vector<int>{leg.hip, leg.knee};
    set_foot(plan, leg, foot);
    used_links_.insert(between->name);
  }

  // One effort for every joint: the body's torque_max. Efforts that differ (a real robot's
  // abduction, hip and knee motors): each joint its own, torque_max the largest.
  void set_efforts(BodyPlan& plan) const {
    plan.torque_max = *efforts_.rbegin();
    if (efforts_.size() > 1) {
      for (PlanJoint& j : plan.joints) {
        j.torque1 = model_->getJoint(j.name)->limits->effort;
        if (j.kind == PlanJoint::Kind::kUniversal) j.torque2 = model_->getJoint(j.name2)->limits->effort;
      }
    }
  }

  [[noreturn]] void fail(const std::string& what) const { throw std::invalid_argument(source_ + ": " + what); }

  // A file's joint angles are URDF's unless its <bipedevo> element says joint_angles="ode", or
  // has no joint_angles at all (the project's files written before the attribute existed).
  bool joint_angles(const TiXmlElement* section) const {
    if (section == nullptr) return true;
    const char* angles = section->Attribute("joint_angles");
    if (angles == nullptr || std::string(angles) == "ode") return false;
    if (std::string(angles) != "urdf") fail("<bipedevo joint_angles> must be \"urdf\" or \"ode\", not \"" + std::string(angles) + "\"");
    return true;
  }

  Vec3 parse_vector(const char* text, const std::string& what) const {
    urdf::Vector3 v;
    try {
      v.init(text);
    } catch (const std::exception& error) {
      fail(what + ": " + error.what());
    }
    return vec(v);
  }

  // Each link's attitude in the zero pose: its parent's turned by its joint's origin (the root's: the world's).
  void find_turns(const urdf::LinkConstSharedPtr& link, const urdf::Rotation& turn) {
    turns_[link->name] = turn;
    for (const auto& j : link->child_joints) {
      find_turns(model_->getLink(j->child_link_name), composed(turn, j->parent_to_joint_origin_transform.rotation));
    }
  }

  const urdf::Rotation& turn_of(const std::string& link) const { return turns_.at(link); }

  // Where a joint's child's frame is from its parent's, in the world's axes.
  Vec3 origin(const urdf::JointConstSharedPtr& joint) const {
    return turned(turn_of(joint->parent_link_name), vec(joint->parent_to_joint_origin_transform.position));
  }

  // The feet of a file that names none: every leaf link with a collision shape at a limb's end that
  // reaches down to within a tenth of the body's height of its lowest such end (a humanoid's hands
  // are limbs' ends too, held high), on the left (+y) or the right of the root where it starts, in
  // pairs from front (+x) to back: one pair for two feet (the paper's biped), "front" and "hind" for
  // four, "front", "middle" and "hind" for six.
  void found_feet(std::vector<std::string>& pairs, std::map<std::pair<std::string, int>, std::string>& feet) const {
    std::vector<std::string> found;
    std::size_t ends = 0;
    const double lowest = lowest_reach();
    std::vector<urdf::LinkSharedPtr> links;
    model_->getLinks(links);
    for (const auto& link : links) {
      if (link->child_joints.empty() && !link->collision_array.empty() && at_a_limbs_end(link)) {
        ++ends;
        if (above_the_ground(link, lowest) <= 0) found.push_back(link->name);
      }
    }
    paired(found, "the tree has " + std::to_string(found.size()) + " leaf links with a collision shape at a limb's end" +
                      (found.size() == ends ? "" : " that reach the ground"),
           pairs, feet);
  }

  // The lowest any of the body's shapes reaches from the root's frame, in the zero pose.
  double lowest_reach() const {
    std::vector<urdf::LinkSharedPtr> links;
    model_->getLinks(links);
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& l : links) {
      if (!l->collision_array.empty()) lowest = std::min(lowest, reach(l));
    }
    return lowest;
  }

  // How far a link's shapes end above the body's lowest shape (LOWEST, lowest_reach), in the zero
  // pose, less a tenth of the body's height (from the root's frame down to that lowest): at most 0
  // for a foot.
  double above_the_ground(const urdf::LinkConstSharedPtr& link, double lowest) const {
    return reach(link) - lowest - std::abs(lowest) / 10;
  }

  // Every foot reaches the ground (above_the_ground): a foot named high (a hand, a knee) would
  // leave the body standing on something else.
  void reach_the_ground(const std::vector<Foot>& feet) const {
    const double lowest = lowest_reach();
    for (const Foot& foot : feet) {
      const urdf::LinkConstSharedPtr link = model_->getLink(foot.link);
      if (above_the_ground(link, lowest) > 0) {
        fail(fmt::format("foot '{}' does not reach the ground: its shapes end {:.3g} above the body's lowest, more than a "
                         "tenth of its height",
                         foot.link, reach(link) - lowest));
      }
    }
  }

  // A link's frame from the root's, in the zero pose.
  Vec3 from_root(urdf::LinkConstSharedPtr link) const {
    Vec3 at{};
    for (; link->parent_joint; link = link->getParent()) at = at + origin(link->parent_joint);
    return at;
  }

  // About how low a link's collision shapes reach from the root's frame, in the zero pose (each
  // shape's centre less its largest half size).
  double reach(const urdf::LinkConstSharedPtr& link) const {
    const Vec3 frame = from_root(link);
    double low = std::numeric_limits<double>::infinity();
    for (const auto& c : link->collision_array) {
      double half = 0;
      if (c->geometry && c->geometry->type == urdf::Geometry::SPHERE) half = static_cast<const urdf::Sphere&>(*c->geometry).radius;
      if (c->geometry && c->geometry->type == urdf::Geometry::CYLINDER) {
        const auto& g = static_cast<const urdf::Cylinder&>(*c->geometry);
        half = std::max(g.radius, g.length / 2);
      }
      if (c->geometry && c->geometry->type == urdf::Geometry::BOX) {
        const auto& d = static_cast<const urdf::Box&>(*c->geometry).dim;
        half = std::max({d.x, d.y, d.z}) / 2;
      }
      low = std::min(low, (frame + turned(turn_of(link->name), vec(c->origin.position))).z - half);
    }
    return low;
  }

  // FEET (link names, as found or as --feet gives them) sided by where they start (+y: left) and
  // paired from front (+x) to back. WHAT says where they came from, for the refusals.
  void paired(const std::vector<std::string>& feet_links, const std::string& what, std::vector<std::string>& pairs,
              std::map<std::pair<std::string, int>, std::string>& feet) const {
    struct Found {
      std::string link;
      Vec3 at;  // its frame from the root's, at the start
    };
    std::vector<Found> found;
    for (const std::string& name : feet_links) {
      const urdf::LinkConstSharedPtr link = model_->getLink(name);
      if (!link) fail("foot '" + name + "' is not a link of the file");
      found.push_back({name, from_root(link)});
    }
    std::stable_sort(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.at.x > b.at.x; });
    static const std::map<std::size_t, std::vector<std::string>> kNames = {
        {2, {""}}, {4, {"front", "hind"}}, {6, {"front", "middle", "hind"}}};
    const auto names = kNames.find(found.size());
    if (names == kNames.end()) {
      fail("no feet named in a <bipedevo> element, and " + what + " (2, 4 or 6 feet are paired; name them with --feet)");
    }
    for (std::size_t k = 0; k < found.size(); ++k) {
      const Found& foot = found[k];
      if (foot.at.y == 0) fail("foot '" + foot.link + "' starts on the trunk's midline: name the feet in a <bipedevo> element");
      const std::string& pair = names->second[k / 2];
      if (k % 2 == 0) pairs.push_back(pair);
      if (!feet.emplace(std::pair{pair, foot.at.y > 0 ? 0 : 1}, foot.link).second) {
        fail("the feet do not pair left and right from front to back ('" + foot.link +
             "'): name them in a <bipedevo> element");
      }
    }
  }

  // A link fixed (through none or more fixed joints) to a body that moves and carries nothing that
  // moves: the end of a limb. A shape fixed to the trunk or to a link partway down a leg (a sensor's
  // box, a shoulder's cover) is not a foot.
  bool at_a_limbs_end(const urdf::LinkConstSharedPtr& link) const {
    urdf::LinkConstSharedPtr body = link;
    while (body->parent_joint && body->parent_joint->type == urdf::Joint::FIXED) body = body->getParent();
    return body->parent_joint != nullptr && moving_children(body).empty();
  }

  // A body with no start given: raised (or lowered) so that its lowest collision shape touches the
  // ground, the root above the origin.
  static void on_the_ground(BodyPlan& plan) {
    const double lowest = lowest_point(plan);
    for (PlanBody& body : plan.bodies) body.frame.z -= lowest;
  }

  // A root link that is only a frame: no mass, no shape, one child, fixed to it.
  static bool massless_frame(const urdf::LinkConstSharedPtr& link) {
    return (!link->inertial || link->inertial->mass == 0) && link->collision_array.empty() &&
           link->child_joints.size() == 1 && link->child_joints.front()->type == urdf::Joint::FIXED;
  }

  // A link's own mass, its inertia about its centre in the world's axes, or none.
  PlanMass mass_of(const urdf::LinkConstSharedPtr& link) const {
    if (!link->inertial || link->inertial->mass == 0) return {};
    const urdf::Inertial& i = *link->inertial;
    return {.mass = i.mass,
            .inertia = turned(composed(turn_of(link->name), i.origin.rotation), {i.ixx, i.iyy, i.izz, i.ixy, i.ixz, i.iyz})};
  }

  // A link's centre of mass from its frame, in the world's axes.
  Vec3 centre_of(const urdf::LinkConstSharedPtr& link) const {
    return turned(turn_of(link->name), vec(link->inertial->origin.position));
  }

  std::vector<urdf::JointConstSharedPtr> moving_children(const urdf::LinkConstSharedPtr& link) const {
    std::vector<urdf::JointConstSharedPtr> out;
    for (const auto& j : link->child_joints) {
      if (j->type != urdf::Joint::FIXED) out.push_back(j);
    }
    return out;
  }

  urdf::JointConstSharedPtr revolute(const urdf::JointConstSharedPtr& joint, const std::string& what) {
    if (!joint) fail("no joint for " + what);
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: break;
      default: fail("joint '" + joint->name + "': its type is not supported (revolute, continuous and fixed joints are)");
    }
    if (!joint->limits) fail("joint '" + joint->name + "': no <limit> (its effort is the motor's torque ceiling)");
    if (!(joint->limits->effort > 0)) fail("joint '" + joint->name + "': its effort (the motor's torque ceiling) must be positive");
    efforts_.insert(joint->limits->effort);
    return joint;
  }

  // A joint's axis as the plan keeps it: the file's, negated when its angles are URDF's (ODE reads a
  // child turned right-handed about an axis as a negative angle). Zeros stay +0.
  Vec3 axis(const urdf::JointConstSharedPtr& joint) const {
    const Vec3 a = turned(turn_of(joint->child_link_name), vec(joint->axis));
    return urdf_angles_ ? flipped(a) : a;
  }

  static bool continuous(const urdf::JointConstSharedPtr& joint) { return joint->type == urdf::Joint::CONTINUOUS; }

  // The stops, and the range the networks map onto: a continuous joint's is -pi..pi.
  static JointRange range(const urdf::JointConstSharedPtr& joint) {
    if (continuous(joint)) return {.min_rad = -std::numbers::pi, .max_rad = std::numbers::pi};
    return {.min_rad = joint->limits->lower, .max_rad = joint->limits->upper};
  }

  // Where a joint starts: at 0, or at the limit nearest 0 when 0 is outside its limits.
  static double start_angle(const urdf::JointConstSharedPtr& joint) {
    const JointRange r = range(joint);
    return std::clamp(0.0, r.min_rad, std::max(r.min_rad, r.max_rad));
  }

  // The collisions' rpy attributes of a link, in document order.
  std::vector<const char*> collision_rpy(const std::string& link) const {
    std::vector<const char*> out;
    for (const TiXmlElement* l = xml_.RootElement()->FirstChildElement("link"); l != nullptr;
         l = l->NextSiblingElement("link")) {
      if (l->Attribute("name") == nullptr || link != l->Attribute("name")) continue;
      for (const TiXmlElement* c = l->FirstChildElement("collision"); c != nullptr; c = c->NextSiblingElement("collision")) {
        const TiXmlElement* o = c->FirstChildElement("origin");
        out.push_back(o != nullptr ? o->Attribute("rpy") : nullptr);
      }
    }
    return out;
  }

  void add_shapes(PlanBody& body, const urdf::LinkConstSharedPtr& link, const Vec3& link_offset) {
    const std::vector<const char*> rpy = collision_rpy(link->name);
    if (rpy.size() != link->collision_array.size()) {
      fail("link '" + link->name + "': " + std::to_string(rpy.size() - link->collision_array.size()) +
           " of its collisions could not be read: a geometry URDF does not have (liburdfdom reads sphere, cylinder, box "
           "and mesh; a capsule is a cylinder with two spheres)");
    }
    for (std::size_t k = 0; k < rpy.size(); ++k) {
      const urdf::Collision& c = *link->collision_array[k];
      const urdf::Rotation& turn = turn_of(link->name);
      PlanShape shape{.link = link->name, .link_offset = link_offset, .origin = turned(turn, vec(c.origin.position))};
      if (rpy[k] != nullptr) {
        const Vec3 r = parse_vector(rpy[k], "link '" + link->name + "' collision rpy");
        if (!(r == Vec3{})) shape.rpy = r;
      }
      shape.rpy = turned(turn, shape.rpy);
      if (!c.geometry) fail("link '" + link->name + "': a collision without geometry");
      switch (c.geometry->type) {
        case urdf::Geometry::SPHERE:
          shape.kind = PlanShape::Kind::kSphere;
          shape.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& g = static_cast<const urdf::Cylinder&>(*c.geometry);
          shape.kind = PlanShape::Kind::kCylinder;
          shape.radius = g.radius;
          shape.length = g.length;
          break;
        }
        case urdf::Geometry::BOX:
          shape.kind = PlanShape::Kind::kBox;
          shape.sides = vec(static_cast<const urdf::Box&>(*c.geometry).dim);
          break;
        default: fail("link '" + link->name + "': a mesh collision is not supported (sphere, cylinder, box are)");
      }
      body.shapes.push_back(shape);
    }
  }

  // The links fixed to LINK (through fixed joints, or joints held because they are on no leg), each
  // with its frame from the body's, depth first.
  void fixed_to(const urdf::LinkConstSharedPtr& link, const Vec3& offset,
                std::vector<std::pair<urdf::LinkConstSharedPtr, Vec3>>& out) const {
    for (const auto& j : link->child_joints) {
      if (j->type != urdf::Joint::FIXED && !locked_.contains(j->name)) continue;
      out.emplace_back(model_->getLink(j->child_link_name), offset + origin(j));
      fixed_to(out.back().first, out.back().second, out);
    }
  }

  int add_body(BodyPlan& plan, const urdf::LinkConstSharedPtr& link, const Vec3& frame) {
    PlanBody body{.name = link->name, .frame = frame, .mass = mass_of(link)};
    if (body.mass.mass != 0) body.centre_of_mass = centre_of(link);
    used_links_.insert(link->name);
    add_shapes(body, link, {});
    // Links fixed to this one join the body: their shapes, and their mass merged into the body's
    // (centre and inertia combined exactly; a massless one changes nothing), in the order of their
    // names, so that the body written out (its fixed links side by side) reads back the same.
    std::vector<std::pair<urdf::LinkConstSharedPtr, Vec3>> fixed;
    fixed_to(link, {}, fixed);
    std::stable_sort(fixed.begin(), fixed.end(), [](const auto& a, const auto& b) { return a.first->name < b.first->name; });
    for (const auto& [child, offset] : fixed) {
      if (const PlanMass mass = mass_of(child); mass.mass != 0) merge_mass(body, mass, offset + centre_of(child));
      used_links_.insert(child->name);
      add_shapes(body, child, offset);
    }
    if (!(body.mass.mass > 0)) {
      fail("link '" + link->name + "' needs an <inertial> with a mass (its own, or of a link fixed to it)");
    }
    plan.bodies.push_back(std::move(body));
    return static_cast<int>(plan.bodies.size()) - 1;
  }

  std::string source_;
  std::vector<std::string> named_feet_;  // --feet: these links are the feet, whatever the file says
  TiXmlDocument xml_;
  urdf::ModelInterfaceSharedPtr model_;
  std::set<std::string> used_links_;
  std::set<std::string> on_legs_;  // the joints of the legs' paths
  std::set<std::string> locked_;   // the moving joints on no leg, held at 0
  std::set<double> efforts_;
  bool urdf_angles_ = true;
  std::map<std::string, urdf::Rotation> turns_;  // each link's attitude in the zero pose
};

}  // namespace

std::string to_urdf(const BodyPlan& plan) {
  plan.validate();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- Written by bipedevo (bipedevo-worker --export-urdf); read with --body. -->\n"
      << "<robot name=\"" << plan.name << "\">\n  <bipedevo" << (plan.urdf_joint_angles ? " joint_angles=\"urdf\"" : "")
      << ">\n    <start xyz=\"" << triple(plan.bodies[0].frame)
      << "\"/>\n";
  for (const PlanLeg& leg : plan.legs) {
    out << "    <foot side=\"" << (leg.side == 0 ? "left" : "right") << "\" link=\""
        << plan.body(leg.lower).shapes[static_cast<std::size_t>(leg.foot_shape)].link << "\"";
    if (!leg.pair.empty()) out << " pair=\"" << leg.pair << "\"";
    out << "/>\n";
  }
  out << "  </bipedevo>\n";
  for (const PlanBody& b : plan.bodies) write_body(out, b);
  const auto axis = [&](const Vec3& a) { return plan.urdf_joint_angles ? flipped(a) : a; };
  for (const PlanJoint& j : plan.joints) {
    const std::string& parent = plan.body(j.parent).name;
    const std::string& child = plan.body(j.child).name;
    if (j.kind == PlanJoint::Kind::kUniversal) {
      out << "  <link name=\"" << j.between << "\"/>\n";
      write_revolute(out, j.name, parent, j.between, j.origin, axis(j.axis1), j.range1, j.continuous1, j.speed1, j.torque(1, plan.torque_max));
      write_revolute(out, j.name2, j.between, child, {}, axis(j.axis2), j.range2, j.continuous2, j.speed2, j.torque(2, plan.torque_max));
    } else {
      write_revolute(out, j.name, parent, child, j.origin, axis(j.axis1), j.range1, j.continuous1, j.speed1, j.torque(1, plan.torque_max));
    }
  }
  out << "</robot>\n";
  return out.str();
}

std::string body_digest(const BodyPlan& body) { return digest_hex(to_urdf(body)); }

std::optional<BodyReference> body_reference(const BodyPlan* body) {
  if (body == nullptr) return std::nullopt;
  return BodyReference{body->name, body_digest(*body)};
}

BodyPlan body_from_urdf(const std::string& text, const std::string& source, const std::vector<std::string>& feet) {
  return Reader(text, source, feet).read();
}

BodyPlan recorded_body(const nlohmann::json& record, const std::string& source) {
  if (!record.is_object() || !record.contains("urdf") || !record["urdf"].is_string() || !record.contains("digest") ||
      !record["digest"].is_string()) {
    throw std::invalid_argument(source + ": its body must be {\"name\", \"digest\", \"urdf\"}");
  }
  BodyPlan body = body_from_urdf(record["urdf"].get<std::string>(), source);
  if (body_digest(body) != record["digest"].get<std::string>()) {
    throw std::invalid_argument(source + ": its body's text does not match its digest (the file was edited)");
  }
  return body;
}

BodyUnits body_units_from_string(const std::string& text) {
  if (text == "si") return {};
  const std::size_t comma = text.find(',');
  BodyUnits units;
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    std::size_t used = 0, used2 = 0;
    units.length = std::stod(text.substr(0, comma), &used);
    units.mass = std::stod(text.substr(comma + 1), &used2);
    if (used != comma || used2 != text.size() - comma - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    units = {0, 0};
  }
  if (!(std::isfinite(units.length) && units.length > 0 && std::isfinite(units.mass) && units.mass > 0)) {
    throw std::invalid_argument("--body-units must be \"si\" or LENGTH,MASS (two positive numbers: ul per unit of the "
                                "file's lengths, um per unit of its masses), not \"" + text + "\"");
  }
  return units;
}

BodyPlan in_units(BodyPlan body, const BodyUnits& units) {
  if (units == BodyUnits{}) return body;
  const double l = units.length, m = units.mass, torque = m * l * l;
  const auto scaled = [l](const Vec3& v) { return Vec3{v.x * l, v.y * l, v.z * l}; };
  for (PlanBody& b : body.bodies) {
    b.frame = scaled(b.frame);
    b.centre_of_mass = scaled(b.centre_of_mass);
    b.mass.mass *= m;
    for (double& i : b.mass.inertia) i *= torque;
    for (PlanShape& s : b.shapes) {
      s.radius *= l;
      s.length *= l;
      s.sides = scaled(s.sides);
      s.link_offset = scaled(s.link_offset);
      s.origin = scaled(s.origin);
    }
  }
  for (PlanJoint& j : body.joints) {
    j.origin = scaled(j.origin);
    j.torque1 *= torque;
    j.torque2 *= torque;
  }
  body.torque_max *= torque;
  // A child's frame is its parent's plus the joint's origin exactly, as the plan requires.
  for (const PlanJoint& j : body.joints) body.bodies[static_cast<std::size_t>(j.child)].frame = body.body(j.parent).frame + j.origin;
  body.validate();
  return body;
}

BodyPlan load_urdf_body(const std::string& path, const std::vector<std::string>& feet, const BodyUnits& units) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return in_units(body_from_urdf(text.str(), path, feet), units);
  } catch (const std::invalid_argument& error) {
    if (units == BodyUnits{}) throw;
    throw std::invalid_argument(path + " in --body-units " + fmt::format("{},{}", units.length, units.mass) + ": " + error.what());
  }
}

double lowest_point(const BodyPlan& plan) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const PlanBody& body : plan.bodies) {
    for (const PlanShape& shape : body.shapes) {
      lowest = std::min(lowest, (body.frame + shape.link_offset + shape.origin).z - depth_below_centre(shape));
    }
  }
  return lowest;
}

}  // namespace bipedevo
