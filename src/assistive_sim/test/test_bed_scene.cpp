#include <gtest/gtest.h>

#include <algorithm>
#include <human_model/pose.hpp>

#include "assistive_sim/bed_scene.hpp"
#include "assistive_sim/human_rig.hpp"

namespace assistive_sim {
namespace {

constexpr double kMattressTop = 0.76;  // props::bed(): mattress top, m

class BedSceneTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    humans_ = std::make_shared<const HumanRigs>(HumanRigs::load());
    furniture_ = BedFurniture::make();
  }
  static std::shared_ptr<const HumanRigs> humans_;
  static std::shared_ptr<const BedFurniture> furniture_;

  /// The supine start pose of bed_bathing.py for `seed`, mapped to description joints.
  static void supine_start(int sex, std::uint64_t seed, Eigen::Isometry3d& base,
                           Eigen::VectorXd& q) {
    const HumanRig& human = humans_->rigs[sex];
    std::mt19937_64 rng(seed);
    const human_model::Configuration pose = human_model::supine_bed_pose(
        human.body, human.limits, human_model::bed_bathing_base_position(), rng);
    q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(human.description.joints.size()));
    for (int i = 0; i < human_model::kNumJoints; ++i) q[human.joint_of[i]] = pose.q[i];
    base = pose.base.transform();
  }
};
std::shared_ptr<const HumanRigs> BedSceneTest::humans_;
std::shared_ptr<const BedFurniture> BedSceneTest::furniture_;

/// Smallest signed distance (m, negative = penetration) over the contacts between entities.
double min_contact_distance(World& world, int entity_a, int entity_b, int* contacts) {
  btDispatcher* dispatcher = world.dynamics().getDispatcher();
  double min_distance = 1e9;
  *contacts = 0;
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const int e0 = World::tag_of(*manifold->getBody0()).entity;
    const int e1 = World::tag_of(*manifold->getBody1()).entity;
    if (!((e0 == entity_a && e1 == entity_b) || (e0 == entity_b && e1 == entity_a))) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const double d = manifold->getContactPoint(c).getDistance();
      if (d < 0.0) ++*contacts;
      min_distance = std::min(min_distance, d);
    }
  }
  return min_distance;
}

TEST_F(BedSceneTest, BedMatchesTheReferenceSurfaceHeight) {
  // The chest (r 0.127) starts at z 0.95 (bed_bathing.py), 6 cm above the mattress top.
  const BodyDescription bed = props::bed();
  ASSERT_EQ(bed.links.size(), 1u);
  double top = 0.0;
  for (const Shape& s : bed.links[0].collision) {
    const Eigen::Vector3d c = s.origin.translation();
    if (std::abs(c.x()) < 0.1 && std::abs(c.y()) < 0.1) {
      top = std::max(top, c.z() + 0.5 * s.box_size.z());
    }
  }
  EXPECT_DOUBLE_EQ(top, kMattressTop);
}

TEST_F(BedSceneTest, TheMattressEdgeFallsAsTheReferenceHullsDo) {
  // A 5 mm probe sphere 2 mm into the expected surface touches the bed, 5 mm above it does not:
  // flat to |x| 0.367, then the measured profile (0.4235, 0.72), (0.478, 0.664), (0.513, 0.594)
  // on both sides (the steeper the face, the more vertical clearance it takes); nothing past the
  // frame.
  const BodyDescription bed = props::bed();
  const BulletShapes shapes(bed, false);
  World world{WorldConfig{}};
  StaticBody body(world, bed, shapes, 0);
  body.set_link_poses({Eigen::Isometry3d::Identity()});
  btSphereShape sphere(0.005f);
  btCollisionObject probe;
  probe.setCollisionShape(&sphere);
  struct Deepest : btCollisionWorld::ContactResultCallback {
    double distance = 1.0;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      distance = std::min(distance, static_cast<double>(point.getDistance()));
      return 0;
    }
  };
  auto touches = [&](double x, double y, double z) {
    probe.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(x, y, z)));
    Deepest deepest;
    world.dynamics().contactTest(&probe, deepest);
    return deepest.distance < 0.0;
  };
  // (x, surface z, vertical clearance at which the probe is clear of that slope's face)
  const double surface[][3] = {
      {0.2, 0.76, 0.008}, {0.395, 0.74, 0.01}, {0.45, 0.692, 0.012}, {0.5, 0.620, 0.018}};
  for (double side : {-1.0, 1.0}) {
    for (double y : {-0.6, 0.0, 0.3}) {
      for (const auto& [x, z, clear] : surface) {
        EXPECT_TRUE(touches(side * x, y, z + 0.003)) << side * x << " " << y;
        EXPECT_FALSE(touches(side * x, y, z + clear)) << side * x << " " << y;
      }
      EXPECT_FALSE(touches(side * 0.53, y, 0.3)) << side << " " << y;
    }
  }
}

TEST_F(BedSceneTest, SettledPersonLiesOnTheBedWithoutSinkingOrFallingOff) {
  BedSceneConfig config;
  BedFurnitureShapes shapes(*furniture_);
  for (int sex = 0; sex < 2; ++sex) {
    const HumanRig& human = humans_->rigs[sex];
    BulletShapes human_shapes(human.description, true);
    for (std::uint64_t seed : {1001u, 7u}) {
      SCOPED_TRACE("sex " + std::to_string(sex) + " seed " + std::to_string(seed));
      Eigen::Isometry3d base;
      Eigen::VectorXd q;
      supine_start(sex, seed, base, q);
      BedSettling settling(*furniture_, shapes, config, human.description, human_shapes, base, q);
      settling.step(config.settle_steps);
      SettledHuman settled;
      settling.read(settled);

      // It came down onto the mattress (chest radius 0.127 above its top; the head on the pillow
      // lifts the chest about 2 cm) and did not slide; the floppy body rolls a little about its
      // long axis (0.17 to 0.35 rad on these seeds, 0.05 without the joint offsets).
      const Eigen::Vector3d start = base.translation(), rest = settled.base.translation();
      EXPECT_NEAR(rest.z(), kMattressTop + 0.127, 0.03);
      EXPECT_LT((rest - start).head<2>().norm(), 0.05);
      EXPECT_LT(Eigen::AngleAxisd(base.linear().transpose() * settled.base.linear()).angle(), 0.45);
      // Every link rests above the mattress footprint (x in [-0.57, 0.37], y in [-1.07, 0.935]).
      for (std::size_t l = 0; l < settled.link_poses.size(); ++l) {
        if (human.description.links[l].collision.empty()) continue;
        const Eigen::Vector3d p = settled.link_poses[l].translation();
        EXPECT_GT(p.x(), -0.57) << human.description.links[l].name;
        EXPECT_LT(p.x(), 0.37) << human.description.links[l].name;
        EXPECT_GT(p.y(), -1.07) << human.description.links[l].name;
        EXPECT_LT(p.y(), 0.935) << human.description.links[l].name;
        EXPECT_GT(p.z(), kMattressTop) << human.description.links[l].name;
        EXPECT_LT(p.z(), kMattressTop + 0.25) << human.description.links[l].name;
      }
      // It touches the bed, sinking in by no more than 1.5 cm anywhere.
      int contacts = 0;
      const double depth = min_contact_distance(settling.world(), 2, 1, &contacts);
      EXPECT_GT(contacts, 3);
      EXPECT_GT(depth, -0.015);
      // And has come to rest.
      EXPECT_LT(from_bullet(settling.human().multibody().getBaseVel()).norm(), 0.02);
    }
  }
}

TEST_F(BedSceneTest, SettlingIsBitwiseDeterministic) {
  BedSceneConfig config;
  BedFurnitureShapes shapes(*furniture_);
  const HumanRig& human = humans_->rigs[0];
  BulletShapes human_shapes(human.description, true);
  Eigen::Isometry3d base;
  Eigen::VectorXd q;
  supine_start(0, 42, base, q);
  SettledHuman a, b;
  settle_supine_human(*furniture_, shapes, config, human.description, human_shapes, base, q, a);
  settle_supine_human(*furniture_, shapes, config, human.description, human_shapes, base, q, b);
  ASSERT_EQ(a.link_poses.size(), b.link_poses.size());
  for (std::size_t l = 0; l < a.link_poses.size(); ++l) {
    EXPECT_TRUE(a.link_poses[l].matrix() == b.link_poses[l].matrix()) << l;
  }
  EXPECT_TRUE(a.q == b.q);
}

TEST_F(BedSceneTest, RejectsAJointVectorOfTheWrongSize) {
  BedSceneConfig config;
  BedFurnitureShapes shapes(*furniture_);
  const HumanRig& human = humans_->rigs[0];
  BulletShapes human_shapes(human.description, true);
  SettledHuman out;
  EXPECT_THROW(settle_supine_human(*furniture_, shapes, config, human.description, human_shapes,
                                   Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(3), out),
               std::invalid_argument);
}

TEST_F(BedSceneTest, NightstandStandsAtTheAnchorPlusTheBaseOffset) {
  World world(WorldConfig{});
  BedFurnitureShapes shapes(*furniture_);
  BedSceneConfig config;
  BedFurnitureInstance furniture(world, *furniture_, shapes, config, BedSceneTags{});
  EXPECT_FALSE(furniture.has_nightstand());
  furniture.add_nightstand(Eigen::Vector3d(-0.2, 0.1, 0.0));
  EXPECT_TRUE(furniture.has_nightstand());
  EXPECT_TRUE(furniture.nightstand_pose().translation().isApprox(Eigen::Vector3d(-1.1, 0.8, 0)));
  EXPECT_THROW(furniture.add_nightstand(Eigen::Vector3d::Zero()), std::logic_error);
}

}  // namespace
}  // namespace assistive_sim
