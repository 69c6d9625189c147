#include "assistive_sim/drinking_task.hpp"

#include <algorithm>
#include <cmath>
#include <human_model/joint_index.hpp>
#include <human_model/pose.hpp>
#include <stdexcept>

#include "assistive_sim/cup.hpp"
#include "assistive_sim/props.hpp"

namespace assistive_sim {
namespace {

const std::string kName = "drinking";
constexpr double kGravity = -9.81;  // env.py world gravity
// m, a water sphere's bounding-box padding: about one sub-step of the fall during settling.
constexpr double kParticlePadding = 0.01;

// Collision groups. As Feeding's food, the water rests in a kinematic copy of the cup that follows
// the robot's cup link; the robot's own cup collides with everything else.
constexpr int kGroupRobot = 1, kGroupStatic = 2, kGroupWater = 16, kGroupCupProxy = 32;
constexpr int kMaskAll = -1;

}  // namespace

int DrinkingConfig::success_count() const {
  return static_cast<int>(std::ceil(task_success_threshold * water_count() - 1e-9));
}

struct DrinkingTask::Scene {
  explicit Scene(const WorldConfig& config) : world(config) {}
  World world;
  std::unique_ptr<StaticBody> ground, wheelchair, human;
  std::unique_ptr<MultiBodyInstance> robot;
  std::unique_ptr<KinematicBody> cup_proxy;
  std::unique_ptr<ParticleSet> water;
};

std::shared_ptr<const DrinkingAssets> DrinkingAssets::load(const DrinkingConfig& config) {
  if (config.sub_steps < 1 || config.water_per_axis < 1 || config.water_settle_steps < 0) {
    throw std::invalid_argument(
        "DrinkingConfig: sub_steps and water_per_axis must be >= 1, water_settle_steps >= 0");
  }
  auto assets = std::make_shared<DrinkingAssets>();
  assets->config = config;
  RobotRigOptions robot;
  robot.tool = jaco_model::jaco::Tool::kCup;
  robot.tool_link = cup::link();
  robot.tool_name = "cup";
  robot.placement = jaco_model::jaco::Task::kDrinking;
  robot.finger_opening = config.finger_opening;
  assets->robot = RobotRig::load(robot);
  assets->humans = HumanRigs::load();
  assets->wheelchair = props::wheelchair();
  assets->ground = props::ground();
  assets->cup_only = props::single_link_body("cup", cup::link());
  assets->water =
      props::single_link_body("water", props::particle(config.water_radius, config.water_mass));
  assets->wheelchair_fcl = std::make_shared<const FclShapes>(assets->wheelchair);
  assets->cup_fcl = std::make_shared<const FclShapes>(assets->cup_only);
  return assets;
}

DrinkingTask::DrinkingTask(std::shared_ptr<const DrinkingAssets> assets)
    : assets_(std::move(assets)),
      robot_shapes_(assets_->robot.body, true),
      wheelchair_shapes_(assets_->wheelchair, false),
      ground_shapes_(assets_->ground, false),
      water_shapes_(assets_->water, true, 0.001, kParticlePadding),
      cup_proxy_shapes_(assets_->cup_only, false),
      person_(assets_->humans),
      robot_collider_(assets_->robot),
      wheelchair_fcl_(assets_->wheelchair_fcl),
      cup_fcl_(assets_->cup_fcl),
      kinematics_data_(assets_->robot.kinematics) {
  wheelchair_fcl_.set_link_poses(std::vector<Eigen::Isometry3d>(1, Eigen::Isometry3d::Identity()));
}

DrinkingTask::~DrinkingTask() = default;

const std::string& DrinkingTask::name() const {
  return kName;
}

SceneView DrinkingTask::scene_view() const {
  SceneView view;
  if (!scene_) return view;
  view.world = &scene_->world;
  // Entity order; the cup proxy (a kinematic copy of the cup) is not drawn.
  view.entity_categories = {"robot", "tool", "human", "furniture", "water", "ground", ""};
  view.markers.push_back({"mouth", person_.mouth(), 0.01});
  // Fixed, from the person's front-left, above: the robot, the cup and the face (as Feeding).
  view.camera.set = true;
  view.camera.eye = Eigen::Vector3d(1.6, -1.7, 1.5);
  view.camera.target = Eigen::Vector3d(-0.1, -0.35, 0.9);
  return view;
}

MultiBodyInstance& DrinkingTask::robot() {
  if (!scene_) throw std::logic_error("DrinkingTask: reset() first");
  return *scene_->robot;
}

Eigen::Isometry3d DrinkingTask::cup_pose() const {
  if (!scene_) throw std::logic_error("DrinkingTask: reset() first");
  return scene_->robot->link_pose(assets_->robot.tool_link);
}

Eigen::Vector3d DrinkingTask::cup_top_centre() const {
  return cup_pose() * cup::top_centre_in_tool();
}

Eigen::Vector3d DrinkingTask::cup_bottom_centre() const {
  return cup_pose() * cup::bottom_centre_in_tool();
}

double DrinkingTask::cup_roll() const {
  return cup::roll_of((cup_pose() * cup::frame_in_tool()).linear());
}

bool DrinkingTask::in_cup(const Eigen::Vector3d& point) const {
  const Eigen::Isometry3d pose = cup_pose();
  return cup::in_cylinder(pose * cup::bottom_centre_in_tool(), pose * cup::top_centre_in_tool(),
                          cup::kPredicateRadius, point);
}

std::vector<Eigen::Vector3d> DrinkingTask::water_positions() const {
  if (!scene_) throw std::logic_error("DrinkingTask: reset() first");
  return scene_->water->positions();
}

void DrinkingTask::place_water(int i, const Eigen::Vector3d& position) {
  if (!scene_) throw std::logic_error("DrinkingTask: reset() first");
  scene_->water->place(i, position);
}

void DrinkingTask::reset(std::uint64_t seed, Eigen::VectorXd& observation) {
  std::mt19937_64 rng(seed);
  build_scene(rng);
  observe(observation);
}

void DrinkingTask::build_scene(std::mt19937_64& rng) {
  const DrinkingConfig& c = assets_->config;
  const RobotRig& rig = assets_->robot;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);

  // The person: as Feeding, the impairment, seated with the head drawn in U(+-30 deg).
  person_.draw(c.impairments, c.gains.arm_kp, c.sub_steps, rng);
  const HumanColliders& human_colliders = person_.colliders();
  const double ground_friction = std::uniform_real_distribution<double>(0.025, 0.5)(rng);

  // Robot start pose: IK at (-0.2, -0.5, 1.1) + U(+-0.05)^3, Euler (0, pi/2, 0), rejecting
  // collisions with the person and the wheelchair (drinking.py).
  StartPoseRequest request;
  request.base = rig.base;
  request.target = rig.ik_target;
  for (int a = 0; a < 3; ++a) request.target.translation()[a] += c.ik_target_jitter * unit(rng);
  request.position_tolerance = c.ik_position_tolerance;
  request.orientation_tolerance = c.ik_orientation_tolerance;
  request.max_attempts = c.ik_max_attempts;
  request.random_first_attempt = true;  // the arm's redundancy varies as with random rest poses
  request.seed = rng();
  const std::vector<const FclBody*> obstacles = {&human_colliders.fcl, &wheelchair_fcl_};
  request.accept = [this, &rig, &obstacles](const Eigen::VectorXd& robot_q) {
    return robot_collider_.collision_free(rig.base, robot_q, obstacles);
  };
  solve_start_pose(rig, kinematics_data_, request, start_pose_);
  start_pose_collision_free_ = start_pose_.solved;

  WorldConfig world_config;
  world_config.solver_iterations = c.solver_iterations;
  world_config.sub_steps = c.sub_steps;
  scene_.reset();
  scene_ = std::make_unique<Scene>(world_config);
  World& world = scene_->world;
  const std::vector<Eigen::Isometry3d> identity(1, Eigen::Isometry3d::Identity());
  const int static_mask = kMaskAll & ~kGroupCupProxy;
  scene_->ground = std::make_unique<StaticBody>(world, assets_->ground, ground_shapes_, kGround,
                                                kGroupStatic, static_mask);
  scene_->ground->set_link_poses(identity);
  scene_->wheelchair = std::make_unique<StaticBody>(world, assets_->wheelchair, wheelchair_shapes_,
                                                    kFurniture, kGroupStatic, static_mask);
  scene_->wheelchair->set_link_poses(identity);
  scene_->human = std::make_unique<StaticBody>(
      world, person_.rig().description, human_colliders.bullet, kHuman, kGroupStatic, static_mask);
  scene_->human->set_link_poses(person_.link_poses());
  scene_->ground->set_friction(ground_friction);

  RobotSpawnOptions spawn;
  spawn.base = rig.base;
  spawn.entity = kRobot;
  spawn.tool_entity = kTool;
  spawn.collision_group = kGroupRobot;
  spawn.collision_mask = kMaskAll & ~(kGroupWater | kGroupCupProxy);
  scene_->robot = spawn_robot(world, rig, robot_shapes_, start_pose_.robot_q, spawn, c.gains);
  scene_->cup_proxy = std::make_unique<KinematicBody>(world, cup_proxy_shapes_.link(0),
                                                      scene_->robot->link_pose(rig.tool_link),
                                                      kCupProxy, kGroupCupProxy, kGroupWater);

  // drinking.py: cup base + (0.01 i - 0.02, 0.01 j - 0.02, 0.01 k + 0.075), world axes.
  ParticleOptions water;
  water.particle = &assets_->water.links[0];
  water.shape = water_shapes_.link(0);
  water.gravity = Eigen::Vector3d(0, 0, kGravity);
  water.entity = kWater;
  water.collision_group = kGroupWater;
  water.collision_mask = kMaskAll & ~kGroupRobot;
  water.rolling_friction = c.water_rolling_friction;
  scene_->water = std::make_unique<ParticleSet>(
      world,
      grid_points(scene_->robot->link_pose(rig.tool_link).translation(), c.water_per_axis,
                  Eigen::Vector3d(0.01, 0.01, 0.01), Eigen::Vector3d(-0.02, -0.02, 0.075)),
      water);
  held_.assign(static_cast<std::size_t>(scene_->water->size()), false);
  for (int s = 0; s < c.water_settle_steps; ++s) simulate_step();
  cup_force_ = world.normal_force_between(kTool, kHuman);
}

void DrinkingTask::simulate_step() {
  scene_->cup_proxy->move_to(scene_->robot->link_pose(assets_->robot.tool_link));
  scene_->world.step();
}

double DrinkingTask::step(const Eigen::VectorXd& action, Eigen::VectorXd& observation,
                          StepInfo& info) {
  if (!scene_) throw std::logic_error("DrinkingTask: step() before reset()");
  const DrinkingConfig& c = assets_->config;
  const RobotRig& rig = assets_->robot;
  World& world = scene_->world;
  MultiBodyInstance& robot = *scene_->robot;

  apply_arm_action(rig, robot, action, c.gains, arm_target_);
  person_.control_step(c.gains.frame_skip, *scene_->human, [this] { simulate_step(); });

  const double robot_force = world.normal_force_between(kRobot, kHuman);
  cup_force_ = world.normal_force_between(kTool, kHuman);

  // drinking.py get_water_rewards: particles in the cup are neither drunk nor spilled.
  const Eigen::Isometry3d cup = robot.link_pose(rig.tool_link);
  const Eigen::Vector3d top = cup * cup::top_centre_in_tool();
  const Eigen::Vector3d bottom = cup * cup::bottom_centre_in_tool();
  const std::vector<Eigen::Vector3d> water = scene_->water->positions();
  for (std::size_t i = 0; i < water.size(); ++i) {
    held_[i] = cup::in_cylinder(bottom, top, cup::kPredicateRadius, water[i]);
  }
  cup_poses_.assign(1, cup);
  cup_fcl_.set_link_poses(cup_poses_);
  ParticleRequest request;
  request.particle_radius = c.water_radius;
  request.target = person_.mouth();
  request.target_radius = c.mouth_radius;
  request.container = &cup_fcl_;
  request.spill_distance = c.spill_distance;
  request.human = &person_.colliders().fcl;
  request.held = &held_;
  const ParticleEvents events =
      scene_->water->evaluate(request, c.water_in_mouth_reward, c.water_spilled_reward);

  HumanPreferenceInputs preference;
  preference.end_effector_speed = robot.link_linear_velocity(rig.end_effector_link).norm();
  preference.nontarget_force = robot_force + cup_force_;
  preference.tool_force = cup_force_;
  preference.particle_hits = events.hits;
  preference.particle_speeds = events.arrival_speed;
  const double roll = cup::roll_of((cup * cup::frame_in_tool()).linear());
  info.reward_terms.clear();
  info.reward_terms.push_back({"distance", -c.distance_weight * (person_.mouth() - top).norm()});
  info.reward_terms.push_back({"action", -c.action_weight * action.norm()});
  info.reward_terms.push_back({"tilt", -c.cup_tilt_weight * std::abs(roll - M_PI / 2)});
  info.reward_terms.push_back({"water", c.drinking_reward_weight * events.reward});
  append_human_preference_terms(c.preferences, preference, info.reward_terms);
  double reward = 0.0;
  for (const RewardTerm& t : info.reward_terms) reward += t.value;
  const int in_mouth = scene_->water->at_target();
  const auto in_cup = std::count(held_.begin(), held_.end(), true);
  info.counters.assign({{"water_in_mouth", static_cast<double>(in_mouth)},
                        {"water_spilled", static_cast<double>(scene_->water->spilled())},
                        {"water_in_cup", static_cast<double>(in_cup)}});
  info.force_on_human = preference.nontarget_force;
  info.success = in_mouth >= c.success_count();
  observe(observation);
  return reward;
}

void DrinkingTask::observe(Eigen::VectorXd& observation) {
  observe_seated_person_task(assets_->robot, *scene_->robot, person_, cup_force_, observation);
}

}  // namespace assistive_sim
