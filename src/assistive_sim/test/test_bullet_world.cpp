#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "assistive_sim/bullet_world.hpp"

namespace assistive_sim {
namespace {

constexpr int kBlock = 0, kArm = 1;

// A static capsule (r 0.04, along y) and, pressed 1 mm into its top, a compound of three stacked
// boxes, the lowest (child 2) a thin "cloth" like the wiper's.
class WorldContactsTest : public testing::Test {
 protected:
  void SetUp() override {
    world_ = std::make_unique<World>(WorldConfig{});
    capsule_ = std::make_unique<btCapsuleShape>(0.04, 0.3);
    arm_ = std::make_unique<btCollisionObject>();
    arm_->setCollisionShape(capsule_.get());
    btTransform along_y = btTransform::getIdentity();  // btCapsuleShape's axis is y already
    arm_->setWorldTransform(along_y);
    World::tag(*arm_, ColliderTag{kArm, 3});
    world_->dynamics().addCollisionObject(arm_.get());

    for (const auto& [half, z] : {std::pair{btVector3(0.02, 0.02, 0.03), 0.04},
                                  std::pair{btVector3(0.05, 0.025, 0.005), 0.005},
                                  std::pair{btVector3(0.045, 0.02, 0.0025), -0.0025}}) {
      boxes_.push_back(std::make_unique<btBoxShape>(half));
      compound_.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, z)),
                              boxes_.back().get());
    }
    btVector3 inertia;
    compound_.calculateLocalInertia(0.3, inertia);
    btTransform start = btTransform::getIdentity();
    start.setOrigin(btVector3(0, 0.05, 0.0445));  // the cloth's bottom 1 mm into the arm
    motion_ = std::make_unique<btDefaultMotionState>(start);
    block_ = std::make_unique<btRigidBody>(0.3, motion_.get(), &compound_, inertia);
    World::tag(*block_, ColliderTag{kBlock, -1});
    world_->dynamics().addRigidBody(block_.get());
    world_->step();  // no gravity: the solver only pushes the block out
  }
  void TearDown() override {
    world_->dynamics().removeRigidBody(block_.get());
    world_->dynamics().removeCollisionObject(arm_.get());
  }

  std::unique_ptr<World> world_;
  std::unique_ptr<btCapsuleShape> capsule_;
  std::unique_ptr<btCollisionObject> arm_;
  std::vector<std::unique_ptr<btBoxShape>> boxes_;
  btCompoundShape compound_;
  std::unique_ptr<btDefaultMotionState> motion_;
  std::unique_ptr<btRigidBody> block_;
};

TEST_F(WorldContactsTest, ManifoldPointsAreOrientedFromTheFirstEntityWithTheirChildShape) {
  std::vector<ManifoldContact> block_arm, arm_block;
  world_->contacts_between(kBlock, kArm, block_arm);
  world_->contacts_between(kArm, kBlock, arm_block);
  ASSERT_FALSE(block_arm.empty());
  ASSERT_EQ(arm_block.size(), block_arm.size());
  for (std::size_t i = 0; i < block_arm.size(); ++i) {
    const ManifoldContact& c = block_arm[i];
    EXPECT_EQ(c.a.entity, kBlock);
    EXPECT_EQ(c.b.entity, kArm);
    EXPECT_EQ(c.b.link, 3);
    EXPECT_EQ(c.child_a, 2);   // the lowest box touches the arm
    EXPECT_EQ(c.child_b, -1);  // the capsule is no compound
    EXPECT_LT(std::abs(c.distance), 0.002);  // at the surface, pushed out by the solver
    EXPECT_NEAR(std::hypot(c.on_b.x(), c.on_b.z()), 0.04, 0.002);  // on the arm's surface
    EXPECT_NEAR((c.on_a - c.on_b).norm(), std::abs(c.distance), 1e-6);
    // The same points seen from the other side.
    EXPECT_EQ(arm_block[i].a.entity, kArm);
    EXPECT_EQ(arm_block[i].child_b, 2);
    EXPECT_EQ(arm_block[i].on_a, c.on_b);
    EXPECT_EQ(arm_block[i].on_b, c.on_a);
  }
  std::vector<ManifoldContact> none;
  world_->contacts_between(kBlock, kBlock + 7, none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace assistive_sim
