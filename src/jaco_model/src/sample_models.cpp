#include "jaco_model/sample_models.hpp"

#include "jaco_model/urdf_loader.hpp"

namespace jaco_model::sample {

Model planar_3dof() {
  static const char* const kUrdf = R"(<robot name="planar_3dof">
  <link name="base"/>
  <joint name="joint_1" type="revolute"><parent link="base"/><child link="link_1"/>
    <axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>
  <link name="link_1"/>
  <joint name="joint_2" type="revolute"><parent link="link_1"/><child link="link_2"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>
  <link name="link_2"/>
  <joint name="joint_3" type="revolute"><parent link="link_2"/><child link="link_3"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>
  <link name="link_3"/>
</robot>)";
  Model model = load_model_from_string(kUrdf, "sample::planar_3dof", ".");
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
  tip.translation() << 0.25, 0.0, 0.0;
  model.add_frame("tip", model.link_id("link_3"), tip);
  return model;
}

}  // namespace jaco_model::sample
