#include "assistive_sim/feeding_task.hpp"

#include <cmath>
#include <fstream>
#include <human_model/kinematics.hpp>
#include <human_model/pose.hpp>
#include <human_model/urdf_export.hpp>
#include <jaco_model/asset_paths.hpp>
#include <jaco_model/forward_kinematics.hpp>
#include <jaco_model/inverse_kinematics.hpp>
#include <jaco_model/jaco.hpp>
#include <jaco_model/mesh_io.hpp>
#include <sstream>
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

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

/// Hull points of the human head: human_model's unit-sphere OBJ scaled by the semi-axes.
std::vector<Eigen::Vector3d> unit_sphere_points(const Eigen::Vector3d& scale) {
  std::istringstream obj(human_model::unit_sphere_obj(6, 10));
  std::vector<Eigen::Vector3d> points;
  std::string line;
  while (std::getline(obj, line)) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream v(line.substr(2));
    Eigen::Vector3d p;
    v >> p.x() >> p.y() >> p.z();
    points.push_back(scale.cwiseProduct(p));
  }
  return points;
}

double wrap_angle(double q) {
  return q - 2 * M_PI * std::floor((q + M_PI) / (2 * M_PI));
}

void write_pose(const Eigen::Isometry3d& pose, Eigen::VectorXd& out, int at) {
  out.segment<3>(at) = pose.translation();
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign per rotation
  out.segment<4>(at + 3) = q.coeffs();      // Eigen stores x, y, z, w
}

/// True for links rigidly attached to the root (they sit in the mount and never move).
std::vector<bool> links_fixed_to_root(const BodyDescription& body) {
  std::vector<bool> fixed(body.links.size(), false);
  fixed[0] = true;
  for (std::size_t j = 0; j < body.joints.size(); ++j) {
    fixed[j + 1] = !body.joints[j].movable() && fixed[body.joints[j].parent_link];
  }
  return fixed;
}

FeedingAssets::Human load_human(human_model::Sex sex) {
  FeedingAssets::Human human;
  human_model::BodyParams params;
  params.sex = sex;
  human.body = human_model::build_body(params);
  human.limits = human_model::nominal_limits(human.body);
  human.description = parse_urdf(
      human_model::to_urdf(human.body),
      [](const std::string&, const Eigen::Vector3d& scale) { return unit_sphere_points(scale); });
  human.joint_of.resize(human_model::kNumJoints);
  human.link_of.resize(human_model::kNumJoints);
  for (int i = 0; i < human_model::kNumJoints; ++i) {
    human.joint_of[i] = human.description.joint_index(human.body.joints[i].name);
    human.link_of[i] = human.description.link_index(human.body.links[i].name);
  }
  human.fcl = std::make_shared<const FclShapes>(human.description);
  return human;
}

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
  std::vector<std::unique_ptr<RigidBodyInstance>> food;
};

std::shared_ptr<const FeedingAssets> FeedingAssets::load(const FeedingConfig& config) {
  auto assets = std::make_shared<FeedingAssets>();
  assets->config = config;
  const std::string urdf_path = jaco_model::default_urdf_path();
  const std::string urdf_directory = directory_of(urdf_path);
  MeshLoader load_mesh = [&urdf_directory](const std::string& uri, const Eigen::Vector3d& scale) {
    const jaco_model::Mesh mesh =
        jaco_model::load_mesh(jaco_model::resolve_mesh_uri(uri, urdf_directory), scale);
    std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(mesh.vertex_count()));
    for (int i = 0; i < mesh.vertex_count(); ++i) points[i] = mesh.vertices.col(i);
    return points;
  };
  assets->robot = parse_urdf(read_file(urdf_path), load_mesh);
  namespace jaco = jaco_model::jaco;
  const jaco::ToolMount& mount = jaco::tool_mount(jaco::Tool::kSpoon);
  attach_fixed_link(assets->robot, jaco::kEndEffectorLink, mount.placement(), props::spoon(),
                    "spoon_weld");
  for (int j = 1; j <= 7; ++j) {
    assets->arm_joints.push_back(assets->robot.joint_index("j2s7s300_joint_" + std::to_string(j)));
  }
  for (int f = 1; f <= 3; ++f) {
    assets->finger_joints.push_back(
        assets->robot.joint_index("j2s7s300_joint_finger_" + std::to_string(f)));
  }
  assets->end_effector_link = assets->robot.link_index(jaco::kEndEffectorLink);
  assets->spoon_link = assets->robot.link_index("spoon");

  assets->kinematics = jaco::load_jaco_model(urdf_path);
  const jaco_model::Model& model = assets->kinematics;
  for (int k = 0; k < model.nq; ++k) {
    assets->kinematics_to_robot_joint.push_back(
        assets->robot.joint_index(model.joints[model.q_joints[k]].name));
  }
  assets->ik_frame = model.frame_id(jaco::kEndEffectorLink);
  assets->spoon_frame = model.frame_id(mount.frame_name);
  const jaco::TaskPlacement& placement = jaco::task_placement(jaco::Task::kFeeding);
  assets->robot_base = placement.base_pose();
  assets->ik_target.translation() = placement.ee_target;
  assets->ik_target.linear() = jaco::rpy_matrix(placement.ee_rpy);

  assets->humans[0] = load_human(human_model::Sex::kMale);
  assets->humans[1] = load_human(human_model::Sex::kFemale);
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
  assets->robot_fcl = std::make_shared<const FclShapes>(assets->robot);
  assets->wheelchair_fcl = std::make_shared<const FclShapes>(assets->wheelchair);
  assets->table_fcl = std::make_shared<const FclShapes>(assets->table);
  assets->spoon_fcl = std::make_shared<const FclShapes>(assets->spoon_only);

  // The nominal start pose: IK at the nominal target, collision-free against the male body with
  // the head straight. Every reset starts its IK from it.
  jaco_model::Data data(model);
  jaco_model::IkRequest request;
  request.frame = assets->ik_frame;
  request.target = assets->robot_base.inverse() * assets->ik_target;
  request.q_seed = 0.5 * (model.lower_limits + model.upper_limits);
  request.position_tolerance = 1e-4;
  request.orientation_tolerance = 1e-3;
  request.max_iterations = 200;
  request.max_attempts = 500;
  request.seed = 1001;  // Assistive Gym's default seed
  jaco_model::IkResult result;
  if (!jaco_model::solve_ik(model, data, request, result)) {
    throw std::runtime_error("FeedingAssets: no IK solution for the nominal start pose");
  }
  assets->nominal_arm_q = result.q.head(7);
  return assets;
}

FeedingTask::FeedingTask(std::shared_ptr<const FeedingAssets> assets)
    : assets_(std::move(assets)),
      robot_shapes_(assets_->robot, true),
      wheelchair_shapes_(assets_->wheelchair, false),
      table_shapes_(assets_->table, false),
      ground_shapes_(assets_->ground, false),
      bowl_shapes_(assets_->bowl, true),
      food_shapes_(assets_->food, true, 0.001, kParticlePadding),
      spoon_proxy_shapes_(assets_->spoon_only, false),
      robot_fcl_(assets_->robot_fcl),
      wheelchair_fcl_(assets_->wheelchair_fcl),
      table_fcl_(assets_->table_fcl),
      spoon_fcl_(assets_->spoon_fcl),
      kinematics_data_(assets_->kinematics) {
  for (int s = 0; s < 2; ++s) {
    human_shapes_[s] = std::make_unique<BulletShapes>(assets_->humans[s].description, false);
    human_fcl_[s] = std::make_unique<FclBody>(assets_->humans[s].fcl);
  }
  const std::vector<bool> fixed = links_fixed_to_root(assets_->robot);
  for (std::size_t l = 0; l < fixed.size(); ++l) {
    if (fixed[l]) robot_fcl_.set_link_enabled(static_cast<int>(l), false);
  }
  const std::vector<Eigen::Isometry3d> identity(1, Eigen::Isometry3d::Identity());
  wheelchair_fcl_.set_link_poses(identity);
  table_fcl_.set_link_poses(identity);
  robot_q_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(assets_->robot.joints.size()));
}

FeedingTask::~FeedingTask() = default;

const std::string& FeedingTask::name() const {
  return kName;
}

MultiBodyInstance& FeedingTask::robot() {
  if (!scene_) throw std::logic_error("FeedingTask: reset() first");
  return *scene_->robot;
}

Eigen::Isometry3d FeedingTask::spoon_pose() const {
  if (!scene_) throw std::logic_error("FeedingTask: reset() first");
  return scene_->robot->link_pose(assets_->spoon_link);
}

std::vector<Eigen::Vector3d> FeedingTask::food_positions() const {
  if (!scene_) throw std::logic_error("FeedingTask: reset() first");
  std::vector<Eigen::Vector3d> out;
  for (const auto& f : scene_->food) out.push_back(f->position());
  return out;
}

void FeedingTask::place_food(int i, const Eigen::Vector3d& position) {
  if (!scene_) throw std::logic_error("FeedingTask: reset() first");
  btRigidBody& body = scene_->food.at(i)->body();
  btTransform t = body.getWorldTransform();
  t.setOrigin(to_bullet(position));
  body.setWorldTransform(t);
  body.setLinearVelocity(btVector3(0, 0, 0));
}

bool FeedingTask::robot_collision_free(const Eigen::VectorXd& robot_q) {
  link_poses(assets_->robot, assets_->robot_base, robot_q, robot_poses_);
  robot_fcl_.set_link_poses(robot_poses_);
  BodyCollisionRequest request;
  request.a = &robot_fcl_;
  BodyCollisionResult result;
  for (const FclBody* other : {human_fcl_[sex_].get(), &table_fcl_, &wheelchair_fcl_}) {
    request.b = other;
    if (collide_bodies(request, result)) return false;
  }
  return true;
}

void FeedingTask::reset(std::uint64_t seed, Eigen::VectorXd& observation) {
  std::mt19937_64 rng(seed);
  build_scene(rng);
  observe(observation);
}

void FeedingTask::build_scene(std::mt19937_64& rng) {
  const FeedingConfig& c = assets_->config;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);

  // The person: sex 50/50, seated pose with the head drawn in U(+-30 deg).
  sex_ = std::bernoulli_distribution(0.5)(rng) ? 0 : 1;
  const FeedingAssets::Human& human = assets_->humans[sex_];
  const human_model::Configuration pose =
      human_model::seated_wheelchair_pose(human.body, human.limits, rng);
  Eigen::VectorXd human_q =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(human.description.joints.size()));
  for (int i = 0; i < human_model::kNumJoints; ++i) human_q[human.joint_of[i]] = pose.q[i];
  link_poses(human.description, pose.base.transform(), human_q, human_poses_);
  human_fcl_[sex_]->set_link_poses(human_poses_);
  head_ = human_poses_[human.link_of[human_model::link::kHead]];
  const human_model::LandmarkDefinition& mouth = human.body.landmark(human_model::Landmark::kMouth);
  mouth_ = (mouth.link == human_model::kBaseLink ? human_poses_[0]
                                                 : human_poses_[human.link_of[mouth.link]]) *
           mouth.offset;

  Eigen::Vector3d bowl_position(-0.15, -0.65, 0.75);  // feeding.py
  bowl_position.x() += c.bowl_jitter * unit(rng);
  bowl_position.y() += c.bowl_jitter * unit(rng);
  const double ground_friction = std::uniform_real_distribution<double>(0.025, 0.5)(rng);

  // Robot start pose: random-restart IK from the nominal pose, rejecting collisions (FCL).
  const jaco_model::Model& model = assets_->kinematics;
  Eigen::Isometry3d target = assets_->ik_target;
  for (int a = 0; a < 3; ++a) target.translation()[a] += c.ik_target_jitter * unit(rng);
  jaco_model::IkRequest request;
  request.frame = assets_->ik_frame;
  request.target = assets_->robot_base.inverse() * target;
  request.q_seed = Eigen::VectorXd::Zero(model.nq);
  for (int k = 0; k < model.nq; ++k) {
    const int joint = assets_->kinematics_to_robot_joint[k];
    for (int a = 0; a < 7; ++a) {
      if (assets_->arm_joints[a] == joint) request.q_seed[k] = assets_->nominal_arm_q[a];
    }
    for (int finger : assets_->finger_joints) {
      if (finger == joint) request.q_seed[k] = c.finger_opening;
    }
  }
  request.position_tolerance = c.ik_position_tolerance;
  request.orientation_tolerance = c.ik_orientation_tolerance;
  request.max_attempts = c.ik_max_attempts;
  request.seed = rng();
  request.accept = [this](const Eigen::VectorXd& q) {
    for (int k = 0; k < static_cast<int>(q.size()); ++k) {
      robot_q_[assets_->kinematics_to_robot_joint[k]] = q[k];
    }
    return robot_collision_free(robot_q_);
  };
  jaco_model::IkResult ik;
  start_pose_collision_free_ = jaco_model::solve_ik(model, kinematics_data_, request, ik);
  for (int k = 0; k < model.nq; ++k) robot_q_[assets_->kinematics_to_robot_joint[k]] = ik.q[k];
  for (int finger : assets_->finger_joints) robot_q_[finger] = c.finger_opening;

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
  scene_->human = std::make_unique<StaticBody>(world, human.description, *human_shapes_[sex_],
                                               kHuman, kGroupStatic, static_mask);
  scene_->human->set_link_poses(human_poses_);
  scene_->ground->set_friction(ground_friction);

  MultiBodyOptions robot_options;
  robot_options.base_pose = assets_->robot_base;
  robot_options.entity = kRobot;
  robot_options.collision_group = kGroupRobot;
  robot_options.collision_mask = kMaskAll & ~(kGroupFood | kGroupSpoonProxy);
  scene_->robot =
      std::make_unique<MultiBodyInstance>(world, assets_->robot, robot_shapes_, robot_options);
  scene_->robot->set_link_entity(assets_->spoon_link, kTool);

  std::vector<int> all_joints(assets_->robot.joints.size());
  for (std::size_t j = 0; j < all_joints.size(); ++j) all_joints[j] = static_cast<int>(j);
  scene_->robot->reset_joints(all_joints, robot_q_);
  scene_->spoon_proxy = std::make_unique<KinematicBody>(
      world, spoon_proxy_shapes_.link(0),
      scene_->robot->link_pose(assets_->spoon_link) * props::spoon_bowl_frame(), kSpoonProxy,
      kGroupSpoonProxy, kGroupFood);
  scene_->robot->set_position_targets(assets_->finger_joints,
                                      Eigen::VectorXd::Constant(3, c.finger_opening), c.finger_kp,
                                      c.finger_max_force);
  scene_->robot->joint_positions(assets_->arm_joints, arm_q_);
  scene_->robot->set_position_targets(assets_->arm_joints, arm_q_, c.robot_kp, c.robot_max_force);

  Eigen::Isometry3d bowl_pose = Eigen::Isometry3d::Identity();
  bowl_pose.translation() = bowl_position;
  scene_->bowl = std::make_unique<RigidBodyInstance>(
      world, assets_->bowl.links[0], bowl_shapes_.link(0), bowl_pose,
      Eigen::Vector3d(0, 0, kGravity), kBowl, kGroupBowl, static_mask);

  const Eigen::Vector3d spoon_position =
      scene_->robot->link_pose(assets_->spoon_link).translation();
  // Two layers of touching spheres, 0.5 mm above the floor (at the spoon origin's height) and
  // above the layer below, 5 mm from the bowl centre toward the handle: that spills less with zero
  // actions than layers centred on the floor (12 vs 6 of 20 seeds without a spill).
  const int n = c.food_per_axis;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.translation() = spoon_position +
                          Eigen::Vector3d(0.01 * i - 0.005, 0.01 * j - 0.005, 0.0105 * k + 0.0055);
        scene_->food.push_back(std::make_unique<RigidBodyInstance>(
            world, assets_->food.links[0], food_shapes_.link(0), p, Eigen::Vector3d(0, 0, kGravity),
            kFood, kGroupFood, kMaskAll & ~kGroupRobot));
        btRigidBody& body = scene_->food.back()->body();
        body.setRollingFriction(static_cast<btScalar>(c.food_rolling_friction));
        body.setSpinningFriction(static_cast<btScalar>(c.food_rolling_friction));
      }
    }
  }
  const std::size_t food = scene_->food.size();
  food_in_world_.assign(food, true);
  food_tracked_.assign(food, true);
  food_active_.assign(food, true);
  food_centres_.resize(food);
  food_in_mouth_ = 0;
  food_spilled_ = 0;
  for (int s = 0; s < c.food_settle_steps; ++s) simulate_step();
  spoon_force_ = world.normal_force_between(kTool, kHuman);
}

void FeedingTask::simulate_step() {
  scene_->spoon_proxy->move_to(scene_->robot->link_pose(assets_->spoon_link) *
                               props::spoon_bowl_frame());
  scene_->world.step();
}

double FeedingTask::step(const Eigen::VectorXd& action, Eigen::VectorXd& observation,
                         StepInfo& info) {
  if (!scene_) throw std::logic_error("FeedingTask: step() before reset()");
  const FeedingConfig& c = assets_->config;
  World& world = scene_->world;
  MultiBodyInstance& robot = *scene_->robot;

  // env.py take_step: target = measured q + frame_skip * 0.05 * clip(a), per-joint limit stop.
  robot.joint_positions(assets_->arm_joints, arm_q_);
  arm_target_ = arm_q_;
  for (int a = 0; a < 7; ++a) {
    const JointDescription& joint = assets_->robot.joints[assets_->arm_joints[a]];
    double delta = c.action_multiplier * std::clamp(action[a], -1.0, 1.0);
    for (int s = 0; s < c.frame_skip; ++s) {
      const double next = arm_target_[a] + delta;
      if (joint.has_limits && (next < joint.lower || next > joint.upper)) {
        delta = 0;
        arm_target_[a] = std::clamp(arm_target_[a], joint.lower, joint.upper);
      } else {
        arm_target_[a] = next;
      }
    }
  }
  robot.set_position_targets(assets_->arm_joints, arm_target_, c.robot_kp, c.robot_max_force);
  for (int s = 0; s < c.frame_skip; ++s) simulate_step();

  const double robot_force = world.normal_force_between(kRobot, kHuman);
  spoon_force_ = world.normal_force_between(kTool, kHuman);

  // feeding.py get_food_rewards, with the predicates evaluated by FCL.
  const Eigen::Isometry3d spoon = robot.link_pose(assets_->spoon_link);
  spoon_poses_.assign(1, spoon * props::spoon_bowl_frame());
  spoon_fcl_.set_link_poses(spoon_poses_);
  for (std::size_t i = 0; i < scene_->food.size(); ++i) {
    food_centres_[i] = scene_->food[i]->position();
  }
  ParticleRequest request;
  request.centres = &food_centres_;
  request.tracked = &food_in_world_;
  request.particle_radius = c.food_radius;
  request.target = mouth_;
  request.target_radius = c.mouth_radius;
  request.container = &spoon_fcl_;
  request.spill_distance = c.spill_distance;
  request.human = human_fcl_[sex_].get();
  query_particles(request, particles_);
  double food_reward = 0.0, mouth_speeds = 0.0, food_hits = 0.0;
  for (std::size_t i = 0; i < scene_->food.size(); ++i) {
    if (food_tracked_[i] && particles_.at_target[i]) {
      food_reward += c.food_in_mouth_reward;
      ++food_in_mouth_;
      mouth_speeds += scene_->food[i]->linear_velocity().norm();
      scene_->food[i]->disable();
      food_in_world_[i] = food_tracked_[i] = food_active_[i] = false;
    } else if (food_tracked_[i] && particles_.spilled[i]) {
      food_reward += c.food_spilled_reward;
      ++food_spilled_;
      food_tracked_[i] = false;
    }
    if (food_active_[i] && particles_.touching_human[i]) {
      food_hits -= 1.0;
      food_active_[i] = false;
    }
  }

  const double distance = (mouth_ - spoon.translation()).norm();
  const double ee_speed = robot.link_linear_velocity(assets_->end_effector_link).norm();
  const double total_force = robot_force + spoon_force_;
  const double high_force = spoon_force_ < c.high_force_threshold ? 0.0 : -spoon_force_;
  info.reward_terms.resize(8);
  info.reward_terms[0] = {"distance", -c.distance_weight * distance};
  info.reward_terms[1] = {"action", -c.action_weight * action.norm()};
  info.reward_terms[2] = {"food", c.food_reward_weight * food_reward};
  info.reward_terms[3] = {"preference_velocity", -c.velocity_weight * ee_speed};
  info.reward_terms[4] = {"preference_force_nontarget", -c.force_nontarget_weight * total_force};
  info.reward_terms[5] = {"preference_high_target_force", c.high_forces_weight * high_force};
  info.reward_terms[6] = {"preference_food_hit", c.food_hit_weight * food_hits};
  info.reward_terms[7] = {"preference_food_velocity", -c.food_velocities_weight * mouth_speeds};
  double reward = 0.0;
  for (const RewardTerm& t : info.reward_terms) reward += t.value;
  info.food_in_mouth = food_in_mouth_;
  info.food_spilled = food_spilled_;
  info.force_on_human = total_force;
  info.success = food_in_mouth_ >= c.success_count();
  observe(observation);
  return reward;
}

void FeedingTask::observe(Eigen::VectorXd& observation) {
  observation.resize(25);
  const Eigen::Isometry3d to_robot = assets_->robot_base.inverse();
  MultiBodyInstance& robot = *scene_->robot;
  const Eigen::Isometry3d spoon = to_robot * robot.link_pose(assets_->spoon_link);
  write_pose(spoon, observation, 0);
  observation.segment<3>(7) = spoon.translation() - to_robot * mouth_;
  for (int a = 0; a < 7; ++a) {
    observation[10 + a] = wrap_angle(robot.joint_position(assets_->arm_joints[a]));
  }
  write_pose(to_robot * head_, observation, 17);
  observation[24] = spoon_force_;
}

}  // namespace assistive_sim
