#include "assistive_sim/feeding_task.hpp"

#include <cmath>
#include <human_model/joint_index.hpp>
#include <human_model/pose.hpp>
#include <stdexcept>

#include "assistive_sim/props.hpp"

namespace assistive_sim {
namespace {

const std::string kName = "feeding";
constexpr double kGravity = -9.81;  // env.py world gravity
// m, a food sphere's bounding-box padding: one step of a fall from the spawn height (~12 mm).
constexpr double kParticlePadding = 0.015;

// Collision groups. The food rests in a kinematic copy of the spoon that follows the robot's
// spoon link (contacts between 1 g spheres and the end of the 7-DoF multibody chain lose their
// resting contacts); the robot's own spoon collides with everything else.
constexpr int kGroupRobot = 1, kGroupStatic = 2, kGroupBowl = 8, kGroupFood = 16,
              kGroupSpoonProxy = 32;
constexpr int kMaskAll = -1;

}  // namespace

int FeedingConfig::success_count() const {
  return static_cast<int>(std::ceil(task_success_threshold * food_count() - 1e-9));
}

struct FeedingTask::Scene {
  explicit Scene(const WorldConfig& config) : world(config) {}
  World world;
  std::unique_ptr<StaticBody> ground, wheelchair, table, human;
  std::unique_ptr<MultiBodyInstance> robot;
  std::unique_ptr<KinematicBody> spoon_proxy;
  std::unique_ptr<RigidBodyInstance> bowl;
  std::unique_ptr<ParticleSet> food;
};

std::shared_ptr<const FeedingAssets> FeedingAssets::load(const FeedingConfig& config) {
  auto assets = std::make_shared<FeedingAssets>();
  assets->config = config;
  RobotRigOptions robot;
  robot.tool = jaco_model::jaco::Tool::kSpoon;
  robot.tool_link = props::spoon();
  robot.tool_name = "spoon";
  robot.placement = jaco_model::jaco::Task::kFeeding;
  robot.finger_opening = config.finger_opening;
  assets->robot = RobotRig::load(robot);
  assets->humans = HumanRigs::load();
  assets->wheelchair = props::wheelchair();
  assets->table = props::table();
  assets->table.links[0].collision[0].origin.translation() += Eigen::Vector3d(0.25, -1.0, 0);
  assets->bowl = props::bowl();
  assets->ground = props::ground();
  // The spoon alone, in its bowl frame (axes of the floor plate), for the food proxy and FCL.
  LinkDescription spoon_in_bowl_frame = props::spoon();
  for (Shape& shape : spoon_in_bowl_frame.collision) {
    shape.origin = props::spoon_bowl_frame().inverse() * shape.origin;
  }
  assets->spoon_only = props::single_link_body("spoon", std::move(spoon_in_bowl_frame));
  assets->food =
      props::single_link_body("food", props::particle(config.food_radius, config.food_mass));
  assets->wheelchair_fcl = std::make_shared<const FclShapes>(assets->wheelchair);
  assets->table_fcl = std::make_shared<const FclShapes>(assets->table);
  assets->spoon_fcl = std::make_shared<const FclShapes>(assets->spoon_only);
  return assets;
}

FeedingTask::FeedingTask(std::shared_ptr<const FeedingAssets> assets)
    : assets_(std::move(assets)),
      robot_shapes_(assets_->robot.body, true),
      wheelchair_shapes_(assets_->wheelchair, false),
      table_shapes_(assets_->table, false),
      ground_shapes_(assets_->ground, false),
      bowl_shapes_(assets_->bowl, true),
      food_shapes_(assets_->food, true, 0.001, kParticlePadding),
      spoon_proxy_shapes_(assets_->spoon_only, false),
      person_(assets_->humans),
      robot_collider_(assets_->robot),
      wheelchair_fcl_(assets_->wheelchair_fcl),
      table_fcl_(assets_->table_fcl),
      spoon_fcl_(assets_->spoon_fcl),
      kinematics_data_(assets_->robot.kinematics) {
  const std::vector<Eigen::Isometry3d> identity(1, Eigen::Isometry3d::Identity());
  wheelchair_fcl_.set_link_poses(identity);
  table_fcl_.set_link_poses(identity);
}

FeedingTask::~FeedingTask() = default;

const std::string& FeedingTask::name() const {
  return kName;
}

SceneView FeedingTask::scene_view() const {
  SceneView view;
  if (!scene_) return view;
  view.world = &scene_->world;
  // Entity order; the spoon proxy (a kinematic copy of the spoon) is not drawn.
  view.entity_categories = {"robot", "tool", "human", "furniture", "bowl", "food", "ground", ""};
  view.markers.push_back({"mouth", person_.mouth(), 0.01});
  // Fixed, from the person's front-left above the table: the robot, spoon, bowl and face.
  view.camera.set = true;
  view.camera.eye = Eigen::Vector3d(1.6, -1.7, 1.5);
  view.camera.target = Eigen::Vector3d(-0.1, -0.35, 0.9);
  return view;
}

MultiBodyInstance& FeedingTask::robot() {
  if (!scene_) throw std::logic_error("FeedingTask: reset() first");
  return *scene_->robot;
}

Eigen::Isometry3d FeedingTask::spoon_pose() const {
  if (!scene_) throw std::logic_error("FeedingTask: reset() first");
  return scene_->robot->link_pose(assets_->robot.tool_link);
}

std::vector<Eigen::Vector3d> FeedingTask::food_positions() const {
  if (!scene_) throw std::logic_error("FeedingTask: reset() first");
  return scene_->food->positions();
}

void FeedingTask::place_food(int i, const Eigen::Vector3d& position) {
  if (!scene_) throw std::logic_error("FeedingTask: reset() first");
  scene_->food->place(i, position);
}

void FeedingTask::reset(std::uint64_t seed, Eigen::VectorXd& observation) {
  std::mt19937_64 rng(seed);
  build_scene(rng);
  observe(observation);
}

void FeedingTask::build_scene(std::mt19937_64& rng) {
  const FeedingConfig& c = assets_->config;
  const RobotRig& rig = assets_->robot;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);

  // The person: sex 50/50, the impairment, seated pose with the head drawn in U(+-30 deg).
  person_.draw(c.impairments, c.gains.arm_kp, 1, rng);
  const HumanColliders& human_colliders = person_.colliders();

  Eigen::Vector3d bowl_position(-0.15, -0.65, 0.75);  // feeding.py
  bowl_position.x() += c.bowl_jitter * unit(rng);
  bowl_position.y() += c.bowl_jitter * unit(rng);
  const double ground_friction = std::uniform_real_distribution<double>(0.025, 0.5)(rng);

  // Robot start pose: random-restart IK from the nominal pose, rejecting collisions (FCL).
  StartPoseRequest request;
  request.base = rig.base;
  request.target = rig.ik_target;
  for (int a = 0; a < 3; ++a) request.target.translation()[a] += c.ik_target_jitter * unit(rng);
  request.position_tolerance = c.ik_position_tolerance;
  request.orientation_tolerance = c.ik_orientation_tolerance;
  request.max_attempts = c.ik_max_attempts;
  request.random_first_attempt = true;  // the arm's redundancy varies as with random rest poses
  request.seed = rng();
  const std::vector<const FclBody*> obstacles = {&human_colliders.fcl, &table_fcl_,
                                                 &wheelchair_fcl_};
  request.accept = [this, &rig, &obstacles](const Eigen::VectorXd& robot_q) {
    return robot_collider_.collision_free(rig.base, robot_q, obstacles);
  };
  solve_start_pose(rig, kinematics_data_, request, start_pose_);
  start_pose_collision_free_ = start_pose_.solved;

  // The Bullet scene, built fresh so that no solver or contact state crosses episodes.
  WorldConfig world_config;
  world_config.solver_iterations = c.solver_iterations;
  scene_.reset();
  scene_ = std::make_unique<Scene>(world_config);
  World& world = scene_->world;
  const std::vector<Eigen::Isometry3d> identity(1, Eigen::Isometry3d::Identity());
  const int static_mask = kMaskAll & ~kGroupSpoonProxy;
  scene_->ground = std::make_unique<StaticBody>(world, assets_->ground, ground_shapes_, kGround,
                                                kGroupStatic, static_mask);
  scene_->ground->set_link_poses(identity);
  scene_->wheelchair = std::make_unique<StaticBody>(world, assets_->wheelchair, wheelchair_shapes_,
                                                    kFurniture, kGroupStatic, static_mask);
  scene_->wheelchair->set_link_poses(identity);
  scene_->table = std::make_unique<StaticBody>(world, assets_->table, table_shapes_, kFurniture,
                                               kGroupStatic, static_mask);
  scene_->table->set_link_poses(identity);
  scene_->human = std::make_unique<StaticBody>(
      world, person_.rig().description, human_colliders.bullet, kHuman, kGroupStatic, static_mask);
  scene_->human->set_link_poses(person_.link_poses());
  scene_->ground->set_friction(ground_friction);

  RobotSpawnOptions spawn;
  spawn.base = rig.base;
  spawn.entity = kRobot;
  spawn.tool_entity = kTool;
  spawn.collision_group = kGroupRobot;
  spawn.collision_mask = kMaskAll & ~(kGroupFood | kGroupSpoonProxy);
  scene_->robot = spawn_robot(world, rig, robot_shapes_, start_pose_.robot_q, spawn, c.gains);
  scene_->spoon_proxy = std::make_unique<KinematicBody>(
      world, spoon_proxy_shapes_.link(0),
      scene_->robot->link_pose(rig.tool_link) * props::spoon_bowl_frame(), kSpoonProxy,
      kGroupSpoonProxy, kGroupFood);

  Eigen::Isometry3d bowl_pose = Eigen::Isometry3d::Identity();
  bowl_pose.translation() = bowl_position;
  scene_->bowl = std::make_unique<RigidBodyInstance>(
      world, assets_->bowl.links[0], bowl_shapes_.link(0), bowl_pose,
      Eigen::Vector3d(0, 0, kGravity), kBowl, kGroupBowl, static_mask);

  // Two layers of touching spheres, 0.5 mm above the floor (at the spoon origin's height) and
  // above the layer below, 5 mm from the bowl centre toward the handle: that spills less with zero
  // actions than layers centred on the floor (12 vs 6 of 20 seeds without a spill).
  ParticleOptions food;
  food.particle = &assets_->food.links[0];
  food.shape = food_shapes_.link(0);
  food.gravity = Eigen::Vector3d(0, 0, kGravity);
  food.entity = kFood;
  food.collision_group = kGroupFood;
  food.collision_mask = kMaskAll & ~kGroupRobot;
  food.rolling_friction = c.food_rolling_friction;
  scene_->food = std::make_unique<ParticleSet>(
      world,
      grid_points(scene_->robot->link_pose(rig.tool_link).translation(), c.food_per_axis,
                  Eigen::Vector3d(0.01, 0.01, 0.0105), Eigen::Vector3d(-0.005, -0.005, 0.0055)),
      food);
  for (int s = 0; s < c.food_settle_steps; ++s) simulate_step();
  spoon_force_ = world.normal_force_between(kTool, kHuman);
}

void FeedingTask::simulate_step() {
  scene_->spoon_proxy->move_to(scene_->robot->link_pose(assets_->robot.tool_link) *
                               props::spoon_bowl_frame());
  scene_->world.step();
}

double FeedingTask::step(const Eigen::VectorXd& action, Eigen::VectorXd& observation,
                         StepInfo& info) {
  if (!scene_) throw std::logic_error("FeedingTask: step() before reset()");
  const FeedingConfig& c = assets_->config;
  World& world = scene_->world;
  MultiBodyInstance& robot = *scene_->robot;

  const RobotRig& rig = assets_->robot;
  apply_arm_action(rig, robot, action, c.gains, arm_target_);
  person_.control_step(c.gains.frame_skip, *scene_->human, [this] { simulate_step(); });

  const double robot_force = world.normal_force_between(kRobot, kHuman);
  spoon_force_ = world.normal_force_between(kTool, kHuman);

  // feeding.py get_food_rewards, with the predicates evaluated by FCL.
  const Eigen::Isometry3d spoon = robot.link_pose(rig.tool_link);
  spoon_poses_.assign(1, spoon * props::spoon_bowl_frame());
  spoon_fcl_.set_link_poses(spoon_poses_);
  ParticleRequest request;
  request.particle_radius = c.food_radius;
  request.target = person_.mouth();
  request.target_radius = c.mouth_radius;
  request.container = &spoon_fcl_;
  request.spill_distance = c.spill_distance;
  request.human = &person_.colliders().fcl;
  const ParticleEvents food =
      scene_->food->evaluate(request, c.food_in_mouth_reward, c.food_spilled_reward);

  const double distance = (person_.mouth() - spoon.translation()).norm();
  HumanPreferenceInputs preference;
  preference.end_effector_speed = robot.link_linear_velocity(rig.end_effector_link).norm();
  preference.nontarget_force = robot_force + spoon_force_;
  preference.tool_force = spoon_force_;
  preference.particle_hits = food.hits;
  preference.particle_speeds = food.arrival_speed;
  info.reward_terms.clear();
  info.reward_terms.push_back({"distance", -c.distance_weight * distance});
  info.reward_terms.push_back({"action", -c.action_weight * action.norm()});
  info.reward_terms.push_back({"food", c.food_reward_weight * food.reward});
  append_human_preference_terms(c.preferences, preference, info.reward_terms);
  double reward = 0.0;
  for (const RewardTerm& t : info.reward_terms) reward += t.value;
  const int in_mouth = scene_->food->at_target();
  info.counters.assign({{"food_in_mouth", static_cast<double>(in_mouth)},
                        {"food_spilled", static_cast<double>(scene_->food->spilled())}});
  info.force_on_human = preference.nontarget_force;
  info.success = in_mouth >= c.success_count();
  observe(observation);
  return reward;
}

void FeedingTask::observe(Eigen::VectorXd& observation) {
  observe_seated_person_task(assets_->robot, *scene_->robot, person_, spoon_force_, observation);
}

}  // namespace assistive_sim
