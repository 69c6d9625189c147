#include "assistive_sim/arm_manipulation_task.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <human_model/joint_index.hpp>
#include <human_model/pose.hpp>
#include <jaco_model/jaco.hpp>
#include <limits>
#include <stdexcept>
#include <string>

#include "assistive_sim/observation.hpp"
#include "assistive_sim/props.hpp"

namespace assistive_sim {

namespace props {

namespace {

/// A convex piece of the scoop: its cross-section in the tool's x-y plane (m) extruded over
/// z in [-half_width, half_width].
Shape scoop_piece(std::initializer_list<std::array<double, 2>> section, double half_width) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& [x, y] : section) points.emplace_back(x, y, 0.0);
  return convex_prism(points, Eigen::Vector3d::UnitZ(), -half_width, half_width, "props::scooper");
}

}  // namespace

LinkDescription scooper() {
  LinkDescription link;
  link.name = "scooper";
  link.mass = 1.0;  // arm_manipulation.py
  // Cross-sections measured from arm_manipulation_scooper_vhacd.obj (mm x 0.001): a scoop 8 cm
  // wide that rises from its tip at x = 0.05, y = 0 to a back wall at x = -0.086, and the handle
  // block the gripper holds (its back face centred on the end-effector origin, tool
  // (-0.14, 0.075, 0), the §4.3 offset seen from the tool).
  auto& c = link.collision;
  constexpr double kScoop = 0.040, kHandle = 0.025;
  c.push_back(scoop_piece({{0.050, -0.0001},
                           {-0.0028, -0.0001},
                           {-0.019, 0.0016},
                           {-0.019, 0.0122},
                           {0.0117, 0.0095},
                           {0.050, 0.0002}},
                          kScoop));  // tip
  c.push_back(scoop_piece({{-0.019, 0.0019},
                           {-0.0307, 0.0045},
                           {-0.0406, 0.0083},
                           {-0.0499, 0.0129},
                           {-0.0566, 0.0173},
                           {-0.0566, 0.0176},
                           {-0.0351, 0.0176},
                           {-0.019, 0.0124}},
                          kScoop));
  c.push_back(scoop_piece({{-0.0569, 0.0176},
                           {-0.0633, 0.0223},
                           {-0.0686, 0.0272},
                           {-0.0523, 0.0272},
                           {-0.036, 0.0179},
                           {-0.036, 0.0176}},
                          kScoop));
  c.push_back(scoop_piece({{-0.0689, 0.0272},
                           {-0.0753, 0.0336},
                           {-0.0808, 0.0409},
                           {-0.0674, 0.0409},
                           {-0.0529, 0.0275},
                           {-0.0529, 0.0272}},
                          kScoop));
  c.push_back(scoop_piece({{-0.0677, 0.0409},
                           {-0.0811, 0.0409},
                           {-0.0863, 0.0490},
                           {-0.0863, 0.0572},
                           {-0.0788, 0.0572}},
                          kScoop));
  c.push_back(scoop_piece(
      {{-0.0863, 0.0572}, {-0.0790, 0.0572}, {-0.0790, 0.0749}, {-0.0863, 0.0749}}, kScoop));
  c.push_back(scoop_piece({{-0.1055, 0.0493},
                           {-0.0863, 0.0493},
                           {-0.0863, 0.0761},
                           {-0.0898, 0.1002},
                           {-0.1055, 0.1002}},
                          kScoop));  // back wall
  c.push_back(scoop_piece(
      {{-0.140, 0.0499}, {-0.1055, 0.0499}, {-0.1055, 0.0627}, {-0.140, 0.0627}}, kHandle));
  c.push_back(
      scoop_piece({{-0.140, 0.0627}, {-0.1055, 0.0627}, {-0.1055, 0.0863}, {-0.140, 0.0863}},
                  0.016));  // the handle's waist
  c.push_back(scoop_piece(
      {{-0.140, 0.0863}, {-0.1055, 0.0863}, {-0.1055, 0.1002}, {-0.140, 0.1002}}, kHandle));
  // PyBullet puts a mesh tool's centre of mass at the mesh origin and takes the inertia of the
  // shape's bounding box (btCompoundShape::calculateLocalInertia).
  link.principal_inertia = box_inertia(link.mass, Eigen::Vector3d(0.190, 0.1003, 0.080));
  return link;
}

Eigen::Vector3d scooper_bowl_centre() {
  return Eigen::Vector3d(-0.03, 0.02, 0.0);
}

}  // namespace props

namespace {

const std::string kName = "arm_manipulation";

// Collision groups: the right arm's links 3-9 touch the rest of the body (human_creation.py keeps
// right arm vs base and links 10-41); its pecs links 0-2 touch only the robot and the furniture.
constexpr int kGroupRobot = 1, kGroupStatic = 2, kGroupBody = 4, kGroupArm = 8, kGroupArmRoot = 16;
constexpr int kMaskAll = -1;

ArmManipulationAssets::Person make_person(const HumanRig& rig) {
  ArmManipulationAssets::Person person;
  const BodyDescription& body = rig.description;
  person.arm.name = body.name + "_right_arm";
  LinkDescription root = body.links[0];
  root.collision.clear();  // the chest stays in the static body
  person.arm.links.push_back(root);
  person.arm_link_in_body.push_back(0);
  std::vector<int> arm_index(body.links.size(), -1);
  arm_index[0] = 0;
  for (int joint : human_model::kRightArmJoints) {
    const int j = rig.joint_of[joint];
    const int link = j + 1;  // joints[j] connects links[j + 1]
    JointDescription description = body.joints[j];
    if (arm_index[description.parent_link] < 0) {
      throw std::logic_error("ArmManipulationAssets: right-arm joint '" + description.name +
                             "' hangs from a link outside the arm chain");
    }
    description.parent_link = arm_index[description.parent_link];
    person.arm.joints.push_back(description);
    person.arm.links.push_back(body.links[link]);
    arm_index[link] = static_cast<int>(person.arm.links.size()) - 1;
    person.arm_link_in_body.push_back(link);
    person.arm_joints.push_back(static_cast<int>(person.arm.joints.size()) - 1);
  }
  person.without_arm = body;
  for (std::size_t a = 1; a < person.arm_link_in_body.size(); ++a) {
    person.without_arm.links[person.arm_link_in_body[a]].collision.clear();
  }
  return person;
}

}  // namespace

std::shared_ptr<const ArmManipulationAssets> ArmManipulationAssets::load(
    const ArmManipulationConfig& config) {
  auto assets = std::make_shared<ArmManipulationAssets>();
  assets->config = config;
  RobotRigOptions options;
  options.tool = jaco_model::jaco::Tool::kScooper;
  options.tool_link = props::scooper();
  options.tool_name = "scooper";
  options.placement = jaco_model::jaco::Task::kArmManipulation;
  options.finger_opening = config.finger_opening;
  assets->robot = RobotRig::load(options);
  assets->humans = HumanRigs::load();
  assets->furniture = BedFurniture::make();
  for (int s = 0; s < 2; ++s) assets->persons[s] = make_person(assets->humans.rigs[s]);
  return assets;
}

struct ArmManipulationTask::Scene {
  explicit Scene(const WorldConfig& config) : world(config) {}
  World world;
  std::unique_ptr<BedFurnitureInstance> furniture;
  std::unique_ptr<StaticBody> body;  // the person without the right arm
  std::unique_ptr<MultiBodyInstance> arm, robot;
};

ArmManipulationTask::ArmManipulationTask(std::shared_ptr<const ArmManipulationAssets> assets)
    : assets_(std::move(assets)),
      robot_shapes_(assets_->robot.body, true),
      furniture_shapes_(*assets_->furniture),
      kinematics_data_(assets_->robot.kinematics) {
  for (int s = 0; s < 2; ++s) {
    const ArmManipulationAssets::Person& person = assets_->persons[s];
    body_com_shapes_[s] = std::make_unique<BulletShapes>(assets_->humans.rigs[s].description, true);
    arm_shapes_[s] = std::make_unique<BulletShapes>(person.arm, true);
    without_arm_shapes_[s] = std::make_unique<BulletShapes>(person.without_arm, false);
  }
}

ArmManipulationTask::~ArmManipulationTask() = default;

const std::string& ArmManipulationTask::name() const {
  return kName;
}

double ArmManipulationTask::arm_score(const Eigen::Vector3d& elbow, const Eigen::Vector3d& stomach,
                                      const Eigen::Vector3d& wrist, const Eigen::Vector3d& waist) {
  return -(elbow - stomach).norm() - (wrist - waist).norm();
}

MultiBodyInstance& ArmManipulationTask::robot() {
  if (!scene_) throw std::logic_error("ArmManipulationTask: reset() first");
  return *scene_->robot;
}

MultiBodyInstance& ArmManipulationTask::human_arm() {
  if (!scene_) throw std::logic_error("ArmManipulationTask: reset() first");
  return *scene_->arm;
}

Eigen::Vector3d ArmManipulationTask::landmark(human_model::Landmark landmark) const {
  if (!scene_) throw std::logic_error("ArmManipulationTask: reset() first");
  return assets_->humans.rigs[sex_].landmark(landmark, human_poses_);
}

Eigen::Isometry3d ArmManipulationTask::tool_pose() const {
  if (!scene_) throw std::logic_error("ArmManipulationTask: reset() first");
  return scene_->robot->link_pose(assets_->robot.tool_link);
}

void ArmManipulationTask::update_human_poses() {
  const std::vector<int>& in_body = assets_->persons[sex_].arm_link_in_body;
  for (std::size_t a = 1; a < in_body.size(); ++a) {
    human_poses_[in_body[a]] = scene_->arm->link_pose(static_cast<int>(a));
  }
}

void ArmManipulationTask::reset(std::uint64_t seed, Eigen::VectorXd& observation) {
  const ArmManipulationConfig& c = assets_->config;
  std::mt19937_64 rng(seed);

  // The person: sex, impairment ('no_tremor'), the supine pose with its joint noise.
  const SupinePersonDraw drawn = draw_supine_person(
      assets_->humans, c.impairments, human_model::arm_manipulation_base_position(), rng);
  sex_ = drawn.sex;
  impairment_ = drawn.impairment;
  const HumanRig& rig = assets_->humans.rigs[sex_];
  const ArmManipulationAssets::Person& person = assets_->persons[sex_];
  const human_model::JointLimits& limits = drawn.limits;
  const human_model::Configuration& pose = drawn.pose;

  // 100 steps at gravity -1 with the motors off, bed friction 5 (a world of its own).
  BedSceneConfig bed;
  bed.bed_friction = c.settle_bed_friction;
  bed.human_base_position = human_model::arm_manipulation_base_position();
  bed.settle_gravity = c.settle_gravity;
  bed.settle_steps = c.settle_steps;
  bed.nightstand_anchor = c.nightstand_anchor;
  Eigen::VectorXd description_q =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rig.description.joints.size()));
  for (int i = 0; i < human_model::kNumJoints; ++i) description_q[rig.joint_of[i]] = pose.q[i];
  SettledHuman settled;
  settle_supine_human(*assets_->furniture, furniture_shapes_, bed, rig.description,
                      *body_com_shapes_[sex_], pose.base.transform(), description_q, settled);

  // The task's world: bed (friction 0.3 from now on), the frozen body, the raised right arm.
  scene_.reset();
  arm_body_ = person.arm;
  for (std::size_t a = 0; a < person.arm_joints.size(); ++a) {
    JointDescription& joint = arm_body_.joints[person.arm_joints[a]];
    joint.lower = limits.lower[static_cast<Eigen::Index>(a)];
    joint.upper = limits.upper[static_cast<Eigen::Index>(a)];
  }
  scene_ = std::make_unique<Scene>(WorldConfig{});
  World& world = scene_->world;
  BedSceneTags tags;
  tags.ground_entity = kGround;
  tags.furniture_entity = kFurniture;
  tags.human_entity = kHuman;
  tags.static_group = kGroupStatic;
  tags.static_mask = kGroupRobot | kGroupArm | kGroupArmRoot;
  scene_->furniture = std::make_unique<BedFurnitureInstance>(world, *assets_->furniture,
                                                             furniture_shapes_, bed, tags);
  scene_->furniture->set_bed_friction(c.bed_friction);
  scene_->body = std::make_unique<StaticBody>(world, person.without_arm, *without_arm_shapes_[sex_],
                                              kHuman, kGroupBody, kGroupRobot | kGroupArm);
  scene_->body->set_link_poses(settled.link_poses);
  human_poses_ = settled.link_poses;

  MultiBodyOptions arm_options;
  arm_options.base_pose = settled.link_poses[0];
  arm_options.entity = kHuman;
  arm_options.collision_group = kGroupArm;
  arm_options.collision_mask = kGroupStatic | kGroupBody | kGroupRobot;
  scene_->arm =
      std::make_unique<MultiBodyInstance>(world, arm_body_, *arm_shapes_[sex_], arm_options);
  MultiBodyInstance& arm = *scene_->arm;
  for (int a = 0; a <= human_model::link::kRightPecs; ++a) {
    btMultiBodyLinkCollider* collider = arm.multibody().getLink(a).m_collider;
    if (!collider) continue;
    world.dynamics().removeCollisionObject(collider);
    world.dynamics().addCollisionObject(collider, kGroupArmRoot, kGroupStatic | kGroupRobot);
  }
  Eigen::VectorXd human_q(human_model::kNumJoints);
  for (int i = 0; i < human_model::kNumJoints; ++i) human_q[i] = settled.q[rig.joint_of[i]];
  human_model::raise_right_arm_for_manipulation(limits, human_q);
  Eigen::VectorXd arm_q(static_cast<Eigen::Index>(person.arm_joints.size()));
  for (std::size_t a = 0; a < person.arm_joints.size(); ++a) {
    arm_q[static_cast<Eigen::Index>(a)] = human_q[static_cast<Eigen::Index>(a)];
  }
  arm.reset_joints(person.arm_joints, arm_q);
  arm.set_position_targets(person.arm_joints, arm_q, c.arm_motor_kp,
                           c.arm_motor_force * impairment_.strength);
  world.set_gravity(&arm.multibody(), Eigen::Vector3d(0, 0, c.settle_gravity));
  for (int s = 0; s < c.arm_fall_steps; ++s) world.step();
  world.set_gravity(&arm.multibody(), Eigen::Vector3d(0, 0, c.gravity));
  update_human_poses();

  // The robot: base-pose search on the start pose and the arm landmarks (§2.3, §2.4).
  const RobotRig& robot_rig = assets_->robot;
  using human_model::Landmark;
  std::vector<Eigen::Vector3d> goals;
  for (Landmark goal :
       {Landmark::kRightWrist, Landmark::kWaist, Landmark::kRightElbow, Landmark::kStomach}) {
    goals.push_back(rig.landmark(goal, human_poses_));
  }
  place_robot_by_the_bed(robot_rig, kinematics_data_, c.base_candidates, c.start_position,
                         c.start_jitter, std::move(goals), rng, base_);
  scene_->furniture->add_nightstand(base_.offset);

  RobotSpawnOptions spawn;
  spawn.entity = kRobot;
  spawn.tool_entity = kTool;
  spawn.collision_group = kGroupRobot;
  spawn.collision_mask = kMaskAll;
  scene_->robot = spawn_placed_robot(world, robot_rig, robot_shapes_, base_, spawn, c.gains);

  best_score_ = arm_score(landmark(Landmark::kRightElbow), landmark(Landmark::kStomach),
                          landmark(Landmark::kRightWrist), landmark(Landmark::kWaist));
  tool_total_force_ = force_on_human_ = 0.0;
  observe(observation);
}

double ArmManipulationTask::tool_force_with(int entity) const {
  return scene_->world.normal_force_between(kTool, entity);
}

double ArmManipulationTask::step(const Eigen::VectorXd& action, Eigen::VectorXd& observation,
                                 StepInfo& info) {
  if (!scene_) throw std::logic_error("ArmManipulationTask: step() before reset()");
  const ArmManipulationConfig& c = assets_->config;
  World& world = scene_->world;
  MultiBodyInstance& robot = *scene_->robot;
  apply_arm_action(assets_->robot, robot, action, c.gains, arm_target_);
  for (int s = 0; s < c.gains.frame_skip; ++s) world.step();
  update_human_poses();

  // Forces (env.py / arm_manipulation.py): tool on the person, robot on the person, the tool's
  // contacts with anything; pressure = tool force / tool-human contact points within 0.01 m.
  const double tool_on_human = tool_force_with(kHuman);
  const double robot_on_human = world.normal_force_between(kRobot, kHuman);
  tool_total_force_ = tool_on_human + tool_force_with(kFurniture) + tool_force_with(kGround);
  force_on_human_ = tool_on_human + robot_on_human;
  int pressure_points = 0;
  btDispatcher& dispatcher = *world.dynamics().getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const int a = World::tag_of(*manifold->getBody0()).entity;
    const int b = World::tag_of(*manifold->getBody1()).entity;
    if (!((a == kTool && b == kHuman) || (a == kHuman && b == kTool))) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      if (manifold->getContactPoint(p).getDistance() <= c.pressure_distance) ++pressure_points;
    }
  }

  using human_model::Landmark;
  const Eigen::Vector3d elbow = landmark(Landmark::kRightElbow);
  const Eigen::Vector3d wrist = landmark(Landmark::kRightWrist);
  const double score =
      arm_score(elbow, landmark(Landmark::kStomach), wrist, landmark(Landmark::kWaist));
  best_score_ = std::max(best_score_, score);
  const double tool_to_elbow = (tool_pose().translation() - elbow).norm();

  info.reward_terms.clear();
  info.reward_terms.push_back({"distance_human", c.distance_human_weight * score});
  // The single Jaco and its one tool play both of arm_manipulation.py's "tools" (right and left),
  // so every per-tool term counts twice: 2 x 0.25 on the tool-elbow distance, and below.
  constexpr double kTools = 2.0;
  info.reward_terms.push_back(
      {"distance_end_effector", -kTools * c.distance_end_effector_weight * tool_to_elbow});
  info.reward_terms.push_back({"action", -c.action_weight * action.norm()});
  // arm_manipulation.py's human_preferences call sums the end-effector speed and the tool
  // pressure over both "tools"; it passes no tool force at target, so the high-target-force term
  // is 0 however hard the scoop lifts (env.py's default 0 < 10 N).
  HumanPreferenceInputs preference;
  preference.end_effector_speed =
      kTools * robot.link_linear_velocity(assets_->robot.end_effector_link).norm();
  preference.nontarget_force = robot_on_human;  // total - tools
  preference.tool_force = 0.0;
  append_human_preference_terms(c.preferences, preference, info.reward_terms);
  const double pressure = pressure_points > 0 ? tool_on_human / pressure_points : 0.0;
  info.reward_terms.push_back(
      {"preference_high_pressure", -c.preferences.high_pressures_weight * kTools * pressure});
  double reward = 0.0;
  for (const RewardTerm& t : info.reward_terms) reward += t.value;
  info.counters.assign({{"best_score", best_score_}});
  info.force_on_human = force_on_human_;
  info.success = best_score_ >= c.task_success_threshold;
  observe(observation);
  return reward;
}

void ArmManipulationTask::observe(Eigen::VectorXd& observation) {
  using O = ArmManipulationObservation;
  observation.resize(O::kSize);
  const Eigen::Isometry3d to_robot = base_.base.inverse();
  MultiBodyInstance& robot = *scene_->robot;
  write_pose(to_robot * tool_pose(), observation, O::kToolPose);
  for (int a = 0; a < 7; ++a) {
    observation[O::kJoints + a] =
        wrap_angle(robot.joint_position(assets_->robot.arm_joints[static_cast<std::size_t>(a)]));
  }
  using human_model::Landmark;
  int at = O::kLandmarks;
  for (Landmark l : {Landmark::kRightShoulder, Landmark::kRightElbow, Landmark::kRightWrist,
                     Landmark::kStomach, Landmark::kWaist}) {
    observation.segment<3>(at) = to_robot * landmark(l);
    at += 3;
  }
  observation[O::kToolForce] = tool_total_force_;
  observation[O::kForceOnHuman] = force_on_human_;
}

SceneView ArmManipulationTask::scene_view() const {
  SceneView view;
  if (!scene_) return view;
  view.world = &scene_->world;
  view.entity_categories = {"robot", "tool", "human", "furniture", "ground"};
  // Where the elbow and the wrist should go.
  view.markers.push_back({"target", landmark(human_model::Landmark::kStomach), 0.02});
  view.markers.push_back({"target", landmark(human_model::Landmark::kWaist), 0.02});
  // Fixed, from the foot of the bed on the person's left, above: the robot and the whole person.
  view.camera.set = true;
  view.camera.eye = Eigen::Vector3d(0.9, -2.2, 2.3);
  view.camera.target = Eigen::Vector3d(-0.8, -0.2, 0.8);
  return view;
}

}  // namespace assistive_sim
