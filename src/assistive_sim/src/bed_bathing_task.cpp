#include "assistive_sim/bed_bathing_task.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <human_model/joint_index.hpp>
#include <human_model/pose.hpp>
#include <limits>
#include <stdexcept>
#include <string>

#include "assistive_sim/observation.hpp"
#include "assistive_sim/props.hpp"

namespace assistive_sim {
namespace {

const std::string kName = "bed_bathing";

// Collision groups: the robot (arm and wiper) touches everything; the static scene (ground,
// furniture, the frozen person) only the robot.
constexpr int kGroupRobot = 1, kGroupStatic = 2;
constexpr int kMaskAll = -1;
// The person's chest: the root of its body description (PyBullet's base link, -1).
constexpr int kPersonBaseLink = 0;

}  // namespace

int BedBathingConfig::success_count(int targets) const {
  return static_cast<int>(std::ceil(task_success_threshold * targets - 1e-9));
}

void bed_bathing_reward_terms(const BedBathingConfig& config, const BedBathingMeasures& measures,
                              std::vector<RewardTerm>& terms) {
  terms.clear();
  terms.push_back({"distance", -config.distance_weight * measures.tool_distance});
  terms.push_back({"action", -config.action_weight * measures.action_norm});
  terms.push_back({"wiping", config.wiping_reward_weight * measures.targets_cleaned});
  HumanPreferenceInputs preference;
  preference.end_effector_speed = measures.end_effector_speed;
  preference.nontarget_force = measures.robot_force;  // total - tool (env.py, BedBathing)
  preference.tool_force = measures.tool_force;
  append_human_preference_terms(config.preferences, preference, terms);
}

int clean_targets(const std::vector<Eigen::Vector3d>& contacts,
                  const std::vector<Eigen::Vector3d>& targets, double radius,
                  std::vector<bool>& cleaned) {
  if (cleaned.size() != targets.size()) {
    throw std::invalid_argument("clean_targets: cleaned: wrong size: expected " +
                                std::to_string(targets.size()) + " (one per target), got " +
                                std::to_string(cleaned.size()));
  }
  if (!(radius > 0)) {
    throw std::invalid_argument("clean_targets: radius must be > 0 (got " + std::to_string(radius) +
                                ")");
  }
  const double radius2 = radius * radius;
  int count = 0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (cleaned[t]) continue;
    for (const Eigen::Vector3d& contact : contacts) {
      if ((contact - targets[t]).squaredNorm() < radius2) {
        cleaned[t] = true;
        ++count;
        break;
      }
    }
  }
  return count;
}

namespace {

/// The pose of an FCL object, copied from its rotation and translation. Not getTransform():
/// Debian's libfcl is built for generic x86-64, so the Transform3d it returns is 16-byte aligned,
/// while this build's Eigen (AVX-512) assumes 64 bytes for that type (UBSan: misaligned
/// reference). Matrix3d and Vector3d carry no such requirement.
Eigen::Isometry3d pose_of(const fcl::CollisionObjectd& object) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = object.getRotation();
  pose.translation() = object.getTranslation();
  return pose;
}

/// Surface points of `capsule` that touch `box`: the capsule's axis sampled every `spacing`, a
/// sample's sphere of the capsule radius within `gap` of the box giving the sphere's point nearest
/// the box. Appends to `out`; returns false when the pair is not a box and a capsule.
bool capsule_box_patch(const fcl::CollisionObjectd& capsule, const fcl::CollisionObjectd& box,
                       double spacing, double gap, std::vector<Eigen::Vector3d>& out) {
  const auto* c = dynamic_cast<const fcl::Capsuled*>(capsule.collisionGeometry().get());
  const auto* b = dynamic_cast<const fcl::Boxd*>(box.collisionGeometry().get());
  if (!c || !b) return false;
  const Eigen::Isometry3d capsule_pose = pose_of(capsule);
  const Eigen::Isometry3d box_pose = pose_of(box);
  const Eigen::Isometry3d box_inverse = box_pose.inverse();
  const Eigen::Vector3d half = 0.5 * b->side;
  const int samples = 1 + static_cast<int>(std::ceil(c->lz / spacing));
  for (int i = 0; i <= samples; ++i) {
    const double z = -0.5 * c->lz + c->lz * i / samples;
    const Eigen::Vector3d centre = capsule_pose * Eigen::Vector3d(0, 0, z);
    const Eigen::Vector3d local = box_inverse * centre;
    const Eigen::Vector3d nearest_local = local.cwiseMax(-half).cwiseMin(half);
    const Eigen::Vector3d to_box = box_pose * nearest_local - centre;
    const double distance = to_box.norm();
    if (distance > c->radius + gap || distance == 0.0) continue;  // apart, or axis inside the box
    out.push_back(centre + c->radius / distance * to_box);
  }
  return true;
}

}  // namespace

void body_contact_points(const FclBody& cloth, const FclBody& human, int max_per_pair,
                         const std::optional<ContactPatch>& patch,
                         std::vector<Eigen::Vector3d>& out) {
  if (max_per_pair < 1) {
    throw std::invalid_argument("body_contact_points: max_per_pair must be >= 1 (got " +
                                std::to_string(max_per_pair) + ")");
  }
  if (patch && !(patch->spacing > 0)) {
    throw std::invalid_argument("body_contact_points: patch spacing must be > 0 (got " +
                                std::to_string(patch->spacing) + ")");
  }
  if (patch && !(patch->gap >= 0)) {
    throw std::invalid_argument("body_contact_points: patch gap must be >= 0 (got " +
                                std::to_string(patch->gap) + ")");
  }
  out.clear();
  const fcl::CollisionRequestd request(static_cast<std::size_t>(max_per_pair), true);
  const double gap = patch ? patch->gap : 0.0;
  for (const auto& a : cloth.objects()) {
    if (!cloth.link_enabled(a.link)) continue;
    fcl::AABBd reach = a.object.getAABB();
    reach.expand(Eigen::Vector3d::Constant(gap));
    for (const auto& b : human.objects()) {
      if (!human.link_enabled(b.link) || !reach.overlap(b.object.getAABB())) continue;
      if (patch && capsule_box_patch(b.object, a.object, patch->spacing, patch->gap, out)) continue;
      fcl::CollisionResultd result;
      fcl::collide(&a.object, &b.object, request, result);
      for (std::size_t c = 0; c < result.numContacts(); ++c)
        out.push_back(result.getContact(c).pos);
    }
  }
}

void manifold_cloth_points(const std::vector<ManifoldContact>& tool_person, int cloth_child,
                           int base_link, double max_distance, std::vector<Eigen::Vector3d>& out) {
  if (!(max_distance >= 0)) {
    throw std::invalid_argument("manifold_cloth_points: max_distance must be >= 0 (got " +
                                std::to_string(max_distance) + ")");
  }
  out.clear();
  for (const ManifoldContact& contact : tool_person) {
    if (contact.child_a == cloth_child && contact.b.link != base_link &&
        contact.distance <= max_distance) {
      out.push_back(contact.on_b);
    }
  }
}

double signed_body_distance(const FclBody& a, const FclBody& b) {
  const fcl::CollisionRequestd contact_request(1, true);
  double deepest = 0.0;
  bool overlap = false;
  for (const auto& x : a.objects()) {
    if (!a.link_enabled(x.link)) continue;
    for (const auto& y : b.objects()) {
      if (!b.link_enabled(y.link) || !x.object.getAABB().overlap(y.object.getAABB())) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(&x.object, &y.object, contact_request, result) == 0) continue;
      overlap = true;
      deepest = std::max(deepest, result.getContact(0).penetration_depth);
    }
  }
  if (overlap) return -deepest;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& x : a.objects()) {
    if (!a.link_enabled(x.link)) continue;
    for (const auto& y : b.objects()) {
      if (!b.link_enabled(y.link)) continue;
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      nearest = std::min(nearest, fcl::distance(&x.object, &y.object, request, result));
    }
  }
  return nearest;
}

std::shared_ptr<const BedBathingAssets> BedBathingAssets::load(const BedBathingConfig& config) {
  auto assets = std::make_shared<BedBathingAssets>();
  assets->config = config;
  RobotRigOptions options;
  options.tool = jaco_model::jaco::Tool::kWiper;
  options.tool_link = props::wiper(config.wiper_urdf_link_inertia);
  options.tool_name = "wiper";
  options.placement = jaco_model::jaco::Task::kBedBathing;
  options.finger_opening = config.finger_opening;
  assets->robot = RobotRig::load(options);
  assets->humans = HumanRigs::load();
  assets->furniture = BedFurniture::make();
  assets->wiper_fcl = std::make_shared<const FclShapes>(
      props::single_link_body("wiper", props::wiper(config.wiper_urdf_link_inertia)));
  assets->cloth_fcl = std::make_shared<const FclShapes>(
      props::single_link_body("wiper_cloth", props::wiper_cloth()));
  return assets;
}

struct BedBathingTask::Scene {
  explicit Scene(const WorldConfig& config) : world(config) {}
  World world;
  std::unique_ptr<BedFurnitureInstance> furniture;
  std::unique_ptr<StaticBody> human;
  std::unique_ptr<MultiBodyInstance> robot;
};

BedBathingTask::BedBathingTask(std::shared_ptr<const BedBathingAssets> assets)
    : assets_(std::move(assets)),
      robot_shapes_(assets_->robot.body, true),
      furniture_shapes_(*assets_->furniture),
      wiper_fcl_(assets_->wiper_fcl),
      cloth_fcl_(assets_->cloth_fcl),
      kinematics_data_(assets_->robot.kinematics) {
  for (int s = 0; s < 2; ++s) {
    const HumanRig& rig = assets_->humans.rigs[s];
    human_com_shapes_[s] = std::make_unique<BulletShapes>(rig.description, true);
    human_colliders_[s] = std::make_unique<HumanColliders>(rig);
  }
}

BedBathingTask::~BedBathingTask() = default;

const std::string& BedBathingTask::name() const {
  return kName;
}

SceneView BedBathingTask::scene_view() const {
  SceneView view;
  if (!scene_) return view;
  view.world = &scene_->world;
  view.entity_categories = {"robot", "tool", "human", "furniture", "ground"};  // Entity order
  for (std::size_t t = 0; t < targets_.size(); ++t) {
    view.markers.push_back({cleaned_[t] ? "cleaned" : "target", targets_[t], 0.01});
  }
  // Fixed, from the robot's side past the nightstand, above: robot, the arm and its targets.
  view.camera.set = true;
  view.camera.eye = Eigen::Vector3d(-1.7, -2.0, 2.1);
  view.camera.target = Eigen::Vector3d(-0.3, -0.1, 0.7);
  return view;
}

MultiBodyInstance& BedBathingTask::robot() {
  if (!scene_) throw std::logic_error("BedBathingTask: reset() first");
  return *scene_->robot;
}

void BedBathingTask::place_targets() {
  const HumanRig& rig = assets_->humans.rigs[sex_];
  targets_.resize(rig.body.bathing_targets.size());
  for (std::size_t t = 0; t < targets_.size(); ++t) {
    const human_model::TargetPoint& target = rig.body.bathing_targets[t];
    targets_[t] = settled_.link_poses[rig.description_link(target.link)] * target.position;
  }
}

Eigen::Vector3d BedBathingTask::landmark(human_model::Landmark landmark) const {
  if (!scene_) throw std::logic_error("BedBathingTask: reset() first");
  return assets_->humans.rigs[sex_].landmark(landmark, settled_.link_poses);
}

Eigen::Isometry3d BedBathingTask::tool_pose() const {
  if (!scene_) throw std::logic_error("BedBathingTask: reset() first");
  return scene_->robot->link_pose(assets_->robot.tool_link);
}

Eigen::Isometry3d BedBathingTask::cloth_pose() const {
  return tool_pose() * props::wiper_cloth_frame();
}

int BedBathingTask::wipe(const std::vector<Eigen::Vector3d>& contacts) {
  if (!scene_) throw std::logic_error("BedBathingTask: reset() first");
  const int count = clean_targets(contacts, targets_, assets_->config.wipe_radius, cleaned_);
  cleaned_count_ += count;
  return count;
}

void BedBathingTask::reset(std::uint64_t seed, Eigen::VectorXd& observation) {
  const BedBathingConfig& c = assets_->config;
  std::mt19937_64 rng(seed);

  // The person: sex, impairment ('random'), the supine pose with its joint noise.
  const SupinePersonDraw person =
      draw_supine_person(assets_->humans, c.impairments, c.bed.human_base_position, rng);
  sex_ = person.sex;
  impairment_ = person.impairment;
  const HumanRig& rig = assets_->humans.rigs[sex_];
  HumanColliders& colliders = *human_colliders_[sex_];
  const human_model::JointLimits& limits = person.limits;
  const human_model::Configuration& pose = person.pose;

  // 100 steps at gravity -1 with the motors off (a world of its own), then frozen.
  Eigen::VectorXd description_q =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rig.description.joints.size()));
  for (int i = 0; i < human_model::kNumJoints; ++i) description_q[rig.joint_of[i]] = pose.q[i];
  settle_supine_human(*assets_->furniture, furniture_shapes_, c.bed, rig.description,
                      *human_com_shapes_[sex_], pose.base.transform(), description_q, settled_);
  pose_.base.position = settled_.base.translation();
  pose_.base.orientation = Eigen::Quaterniond(settled_.base.linear());
  for (int i = 0; i < human_model::kNumJoints; ++i) pose_.q[i] = settled_.q[rig.joint_of[i]];
  tremor_ = TremorMotion(EpisodeImpairment{impairment_, limits}, pose_, c.gains.arm_kp, 1);
  iteration_ = 0;
  // A trembling person is posed from its joint angles from now on; posing the settled ones
  // once here keeps the body still when the arm starts to move (Bullet's float link poses
  // differ from them by about 0.1 mm).
  if (tremor_.active()) rig.link_poses(pose_, settled_.link_poses);
  colliders.fcl.set_link_poses(settled_.link_poses);
  place_targets();
  cleaned_.assign(targets_.size(), false);
  cleaned_count_ = 0;

  // The robot: base-pose search on the start pose and the arm landmarks (§2.3).
  const RobotRig& robot_rig = assets_->robot;
  using human_model::Landmark;
  std::vector<Eigen::Vector3d> goals;
  for (Landmark goal : {Landmark::kRightShoulder, Landmark::kRightElbow, Landmark::kRightWrist}) {
    goals.push_back(rig.landmark(goal, settled_.link_poses));
  }
  place_robot_by_the_bed(robot_rig, kinematics_data_, c.base_candidates, c.start_position,
                         c.start_jitter, std::move(goals), rng, base_);

  // The task's world: bed, nightstand (sharing the base offset), the frozen person, the robot.
  scene_.reset();
  scene_ = std::make_unique<Scene>(WorldConfig{});
  World& world = scene_->world;
  BedSceneTags tags;
  tags.ground_entity = kGround;
  tags.furniture_entity = kFurniture;
  tags.human_entity = kHuman;
  tags.static_group = kGroupStatic;
  tags.static_mask = kGroupRobot;
  scene_->furniture = std::make_unique<BedFurnitureInstance>(world, *assets_->furniture,
                                                             furniture_shapes_, c.bed, tags);
  scene_->furniture->add_nightstand(base_.offset);
  scene_->human = std::make_unique<StaticBody>(world, rig.description, colliders.bullet, kHuman,
                                               kGroupStatic, kGroupRobot);
  scene_->human->set_link_poses(settled_.link_poses);

  RobotSpawnOptions spawn;
  spawn.entity = kRobot;
  spawn.tool_entity = kTool;
  spawn.collision_group = kGroupRobot;
  spawn.collision_mask = kMaskAll;
  scene_->robot = spawn_placed_robot(world, robot_rig, robot_shapes_, base_, spawn, c.gains);

  tool_total_force_ = 0.0;
  observe(observation);
}

double BedBathingTask::step(const Eigen::VectorXd& action, Eigen::VectorXd& observation,
                            StepInfo& info) {
  if (!scene_) throw std::logic_error("BedBathingTask: step() before reset()");
  const BedBathingConfig& c = assets_->config;
  World& world = scene_->world;
  MultiBodyInstance& robot = *scene_->robot;
  const RobotRig& rig = assets_->robot;
  apply_arm_action(rig, robot, action, c.gains, arm_target_);
  tremor_.set_targets(++iteration_);
  const HumanRig& human_rig = assets_->humans.rigs[sex_];
  for (int s = 0; s < c.gains.frame_skip; ++s) {
    move_trembling_person(tremor_, human_rig, pose_, settled_.link_poses, *scene_->human);
    world.step();
  }
  if (tremor_.active()) {  // env.py update_targets: the targets follow the arm
    human_colliders_[sex_]->fcl.set_link_poses(settled_.link_poses);
    place_targets();
  }

  // Forces (bed_bathing.py): the wiper and the arm on the person; the wiper with anything.
  BedBathingMeasures measures;
  measures.tool_force = world.normal_force_between(kTool, kHuman);
  measures.robot_force = world.normal_force_between(kRobot, kHuman);
  tool_total_force_ = measures.tool_force + world.normal_force_between(kTool, kFurniture) +
                      world.normal_force_between(kTool, kGround);

  // The cloth's contacts with the person clean targets; the distance term is the whole wiper's.
  const Eigen::Isometry3d tool = tool_pose();
  const FclBody& human = human_colliders_[sex_]->fcl;
  tool_poses_.assign(1, tool);
  wiper_fcl_.set_link_poses(tool_poses_);
  if (c.cloth_contact_source == ClothContactSource::kManifold) {
    world.contacts_between(kTool, kHuman, manifold_contacts_);
    manifold_cloth_points(manifold_contacts_, props::kWiperClothShape, kPersonBaseLink,
                          c.cloth_contact_distance, contacts_);
  } else {
    tool_poses_[0] = tool * props::wiper_cloth_frame();
    cloth_fcl_.set_link_poses(tool_poses_);
    const std::optional<ContactPatch> patch =
        c.cloth_contact_source == ClothContactSource::kPatch
            ? std::optional<ContactPatch>(c.cloth_contact_patch)
            : std::nullopt;
    body_contact_points(cloth_fcl_, human, c.cloth_contacts, patch, contacts_);
  }
  measures.targets_cleaned = wipe(contacts_);
  measures.tool_distance = signed_body_distance(wiper_fcl_, human);
  measures.action_norm = action.norm();
  measures.end_effector_speed = robot.link_linear_velocity(rig.end_effector_link).norm();

  bed_bathing_reward_terms(c, measures, info.reward_terms);
  double reward = 0.0;
  for (const RewardTerm& t : info.reward_terms) reward += t.value;
  info.counters.assign({{"targets_cleaned", static_cast<double>(cleaned_count_)},
                        {"targets", static_cast<double>(targets_.size())}});
  info.force_on_human = measures.robot_force + measures.tool_force;
  info.success = cleaned_count_ >= c.success_count(static_cast<int>(targets_.size()));
  observe(observation);
  return reward;
}

void BedBathingTask::observe(Eigen::VectorXd& observation) {
  using O = BedBathingObservation;
  observation.resize(O::kSize);
  const Eigen::Isometry3d to_robot = base_.base.inverse();
  MultiBodyInstance& robot = *scene_->robot;
  write_pose(to_robot * cloth_pose(), observation, O::kClothPose);
  for (int a = 0; a < 7; ++a) {
    observation[O::kJoints + a] =
        wrap_angle(robot.joint_position(assets_->robot.arm_joints[static_cast<std::size_t>(a)]));
  }
  using human_model::Landmark;
  observation.segment<3>(O::kShoulder) = to_robot * landmark(Landmark::kRightShoulder);
  observation.segment<3>(O::kElbow) = to_robot * landmark(Landmark::kRightElbow);
  observation.segment<3>(O::kWrist) = to_robot * landmark(Landmark::kRightWrist);
  observation[O::kToolForce] = tool_total_force_;
}

}  // namespace assistive_sim
