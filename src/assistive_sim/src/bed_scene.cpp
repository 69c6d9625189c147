#include "assistive_sim/bed_scene.hpp"

#include <stdexcept>
#include <string>

#include "assistive_sim/props.hpp"

namespace assistive_sim {
namespace props {
namespace {

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

/// A box given by its extents along each axis (min, max), in the body frame.
Shape box_between(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  return Shape::box(hi - lo, at(centre.x(), centre.y(), centre.z()));
}

/// One rounded long edge of the mattress: the measured profile (|x|, top z) extruded along y, on
/// the side of `side` (-1 or +1), down to the frame block at z = 0.56.
Shape mattress_edge(double side) {
  constexpr double kProfile[][2] = {{0.367, 0.76},  {0.4235, 0.72}, {0.478, 0.664},
                                    {0.513, 0.594}, {0.513, 0.56},  {0.367, 0.56}};
  std::vector<Eigen::Vector3d> section;
  for (const auto& [x, z] : kProfile) section.emplace_back(side * x, 0.0, z);
  return convex_prism(section, Eigen::Vector3d::UnitY(), -1.07, 0.935, "props::bed mattress edge");
}

}  // namespace

BodyDescription bed() {
  LinkDescription link;
  link.name = "bed";
  auto& s = link.collision;
  // Sizes from bed_single_reduced_vhacd.obj x 1.1, rotated y-up to z-up (module comment).
  s.push_back(box_between({-0.367, -1.07, 0.56}, {0.367, 0.935, 0.76}));  // mattress, flat top
  s.push_back(mattress_edge(-1.0));
  s.push_back(mattress_edge(+1.0));
  s.push_back(box_between({-0.517, -1.1, 0.14}, {0.517, 1.1, 0.56}));      // frame block
  s.push_back(box_between({-0.40, 0.35, 0.76}, {0.36, 0.93, 0.82}));       // pillow
  s.push_back(box_between({-0.517, 1.108, 0.0}, {0.517, 1.168, 1.16}));    // headboard
  s.push_back(box_between({-0.517, -1.168, 0.0}, {0.517, -1.108, 0.54}));  // footboard
  return single_link_body("bed", std::move(link));
}

BodyDescription nightstand() {
  LinkDescription link;
  link.name = "nightstand";
  link.collision.push_back(Shape::box(Eigen::Vector3d(0.55, 0.578, 0.673), at(0, -0.0125, 0.3365)));
  return single_link_body("nightstand", std::move(link));
}

}  // namespace props

std::shared_ptr<const BedFurniture> BedFurniture::make() {
  auto furniture = std::make_shared<BedFurniture>();
  furniture->ground = props::ground();
  furniture->bed = props::bed();
  furniture->nightstand = props::nightstand();
  return furniture;
}

BedFurnitureShapes::BedFurnitureShapes(const BedFurniture& furniture)
    : ground(furniture.ground, false),
      bed(furniture.bed, false),
      nightstand(furniture.nightstand, false) {}

BedFurnitureInstance::BedFurnitureInstance(World& world, const BedFurniture& furniture,
                                           const BedFurnitureShapes& shapes,
                                           const BedSceneConfig& config, const BedSceneTags& tags)
    : world_(world), furniture_(furniture), shapes_(shapes), config_(config), tags_(tags) {
  ground_ = std::make_unique<StaticBody>(world, furniture.ground, shapes.ground, tags.ground_entity,
                                         tags.static_group, tags.static_mask);
  ground_->set_link_poses({Eigen::Isometry3d::Identity()});
  bed_pose_.translation() = config.bed_position;
  bed_ = std::make_unique<StaticBody>(world, furniture.bed, shapes.bed, tags.furniture_entity,
                                      tags.static_group, tags.static_mask);
  bed_->set_link_poses({bed_pose_});
  bed_->set_friction(config.bed_friction);
}

void BedFurnitureInstance::add_nightstand(const Eigen::Vector3d& offset) {
  if (nightstand_) throw std::logic_error("BedFurnitureInstance: the nightstand is already placed");
  nightstand_pose_ = Eigen::Isometry3d::Identity();
  nightstand_pose_.translation() = config_.nightstand_anchor + offset;
  nightstand_ =
      std::make_unique<StaticBody>(world_, furniture_.nightstand, shapes_.nightstand,
                                   tags_.furniture_entity, tags_.static_group, tags_.static_mask);
  nightstand_->set_link_poses({nightstand_pose_});
}

void BedFurnitureInstance::set_bed_friction(double friction) {
  bed_->set_friction(friction);
}

namespace {

// Entities of the settling world (it holds nothing else).
enum SettleEntity { kSettleGround = 0, kSettleBed = 1, kSettleHuman = 2 };
constexpr int kGroupStatic = 2, kGroupHuman = 4;

BedSceneTags settle_tags() {
  BedSceneTags tags;
  tags.ground_entity = kSettleGround;
  tags.furniture_entity = kSettleBed;
  tags.human_entity = kSettleHuman;
  tags.static_group = kGroupStatic;
  tags.static_mask = kGroupHuman;
  tags.human_group = kGroupHuman;
  tags.human_mask = kGroupStatic;
  return tags;
}

}  // namespace

BedSettling::BedSettling(const BedFurniture& furniture, const BedFurnitureShapes& shapes,
                         const BedSceneConfig& config, const BodyDescription& human,
                         const BulletShapes& human_com_shapes, const Eigen::Isometry3d& base_pose,
                         const Eigen::VectorXd& q) {
  if (q.size() != static_cast<Eigen::Index>(human.joints.size())) {
    throw std::invalid_argument("BedSettling: q: wrong size: expected " +
                                std::to_string(human.joints.size()) + " (joints of '" + human.name +
                                "'), got " + std::to_string(q.size()));
  }
  if (config.settle_steps < 0) {
    throw std::invalid_argument("BedSettling: config.settle_steps must be >= 0 (got " +
                                std::to_string(config.settle_steps) + ")");
  }
  world_ = std::make_unique<World>(WorldConfig{});
  const BedSceneTags tags = settle_tags();
  furniture_ = std::make_unique<BedFurnitureInstance>(*world_, furniture, shapes, config, tags);
  MultiBodyOptions options;
  options.base_pose = base_pose;
  options.fixed_base = false;
  options.entity = tags.human_entity;
  options.collision_group = tags.human_group;
  options.collision_mask = tags.human_mask;
  human_ = std::make_unique<MultiBodyInstance>(*world_, human, human_com_shapes, options);
  std::vector<int> joints(human.joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) joints[j] = static_cast<int>(j);
  human_->reset_joints(joints, q);
  set_gravity(config.settle_gravity);
}

BedSettling::~BedSettling() {
  human_.reset();
  furniture_.reset();
}

void BedSettling::set_gravity(double gravity_z) {
  world_->set_gravity(&human_->multibody(), Eigen::Vector3d(0, 0, gravity_z));
}

void BedSettling::step(int steps) {
  for (int s = 0; s < steps; ++s) world_->step();
}

void BedSettling::read(SettledHuman& out) const {
  const BodyDescription& body = human_->description();
  out.base = human_->link_pose(0);
  out.q.resize(static_cast<Eigen::Index>(body.joints.size()));
  for (std::size_t j = 0; j < body.joints.size(); ++j) {
    out.q[static_cast<Eigen::Index>(j)] =
        body.joints[j].movable() ? human_->joint_position(static_cast<int>(j)) : 0.0;
  }
  out.link_poses.resize(body.links.size());
  for (std::size_t l = 0; l < body.links.size(); ++l) {
    out.link_poses[l] = human_->link_pose(static_cast<int>(l));
  }
}

void settle_supine_human(const BedFurniture& furniture, const BedFurnitureShapes& shapes,
                         const BedSceneConfig& config, const BodyDescription& human,
                         const BulletShapes& human_com_shapes, const Eigen::Isometry3d& base_pose,
                         const Eigen::VectorXd& q, SettledHuman& out) {
  BedSettling settling(furniture, shapes, config, human, human_com_shapes, base_pose, q);
  settling.step(config.settle_steps);
  settling.read(out);
}

}  // namespace assistive_sim
