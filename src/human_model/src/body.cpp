#include "human_model/body.hpp"

#include <stdexcept>

#include "angles.hpp"
#include "human_model/bathing_targets.hpp"
#include "human_model/shape_inertia.hpp"

namespace human_model {
namespace {

constexpr double kTargetSpacing = 0.03;  // bed_bathing.py distance_between_points

/// Every length of reference section 3.3 (human_creation.py) for one body, scales applied:
/// radii follow radius_scale, lengths along the limbs height_scale, as the reference does.
struct Dimensions {
  double mass;
  Capsule chest, pecs, neck, upper_arm, forearm, stomach, hips, thigh, shin, foot;
  double hand_radius, elbow_visual_radius;
  double pecs_capsule_x;  // |x| of the pecs capsule centre in the pecs link
  double pecs_joint_z;    // pecs_x and pecs_y joint offsets (each)
  double neck_joint_z, neck_capsule_z, head_joint_z;
  double shoulder_joint_x;  // |x| of shoulder_x from the pecs link
  double elbow_joint_z, wrist_joint_z;
  double stomach_joint_z, waist_joint_z, hips_capsule_z;
  double hip_joint_x, hip_joint_z, knee_joint_z, ankle_joint_z;
  double foot_capsule_y, foot_capsule_z;
  Ellipsoid head;
  Eigen::Vector3d head_centre;  // in the head link frame
  // The face of the reference's head mesh (measured on its convex hulls, README): a vertical
  // capsule whose front passes 2 mm in front of the mouth from the chin to the forehead, and the
  // nose, a short vertical capsule above the mouth; both inside the head's mass (the ellipsoid's).
  Capsule face, nose;
  Eigen::Vector3d face_centre, nose_centre;  // in the head link frame
  Eigen::Vector3d mouth;                     // in the head link frame (feeding.py / drinking.py)
};

Dimensions dimensions(const BodyParams& p) {
  const double rs = p.radius_scale, hs = p.height_scale;
  Dimensions d{};
  if (p.sex == Sex::kMale) {
    d.mass = 78.4;  // config.ini human_male mass
    d.chest = {0.127 * rs, 0.056};
    d.pecs = {0.106 * rs, 0.253 / 8};
    d.pecs_capsule_x = 0.253 / 2.5 - 0.253 / 16;
    d.pecs_joint_z = 0.1415 / 2 * hs;
    d.neck_joint_z = 0.1515 * hs;
    d.neck = {0.06 * rs, 0.124 * hs};
    d.neck_capsule_z = (0.2565 - 0.1415 - 0.025) * hs;
    d.head_joint_z = (0.399 - 0.1415 - 0.1205) * hs;
    d.shoulder_joint_x = 0.106 * rs + 0.073;
    d.upper_arm = {0.043 * rs, 0.279 * hs};
    d.elbow_joint_z = 0.279 * hs;
    d.forearm = {0.033 * rs, 0.257 * hs};
    d.wrist_joint_z = 0.033 * rs + 0.257 * hs;
    d.hand_radius = 0.043 * rs;
    d.elbow_visual_radius = (0.043 + 0.033) / 2 * rs;
    d.stomach_joint_z = 0.156 * hs;
    d.stomach = {0.1205 * rs, 0.049};
    d.waist_joint_z = 0.08125 * hs;
    d.hips = {0.1335 * rs, 0.094};
    d.hips_capsule_z = 0.08125 * hs;
    d.hip_joint_x = 0.08 * rs + 0.009;
    d.hip_joint_z = 0.08125 * hs;
    d.thigh = {0.08 * rs, 0.424 * hs};
    d.knee_joint_z = 0.424 * hs;
    d.shin = {0.05 * rs, 0.403 * hs};
    d.ankle_joint_z = 0.403 * hs + 0.025;
    d.foot = {0.05 * rs, 0.215 * hs};
    d.foot_capsule_y = 0.1;
    d.foot_capsule_z = 0.025 * rs;
    d.head.semi_axes = Eigen::Vector3d(0.075, 0.10, 0.115);
    d.head_centre = Eigen::Vector3d(0.0, -0.02, 0.095);
    d.mouth = Eigen::Vector3d(0.0, -0.11, 0.03);
    d.face = {0.045, 0.125};
    d.face_centre = Eigen::Vector3d(0.0, -0.067, 0.0875);
    d.nose = {0.012, 0.03};
    d.nose_centre = Eigen::Vector3d(0.0, -0.114, 0.075);
  } else {
    d.mass = 62.5;  // config.ini human_female mass
    d.chest = {0.127 * rs, 0.01};
    d.pecs = {0.092 * rs, 0.225 / 8};
    d.pecs_capsule_x = 0.225 / 2.5 - 0.225 / 16;
    d.pecs_joint_z = 0.132 / 2 * hs;
    d.neck_joint_z = 0.132 * hs;
    d.neck = {0.05 * rs, 0.121 * hs};
    d.neck_capsule_z = (0.2565 - 0.1415 - 0.025) * hs;
    d.head_joint_z = 0.12 * hs;
    d.shoulder_joint_x = 0.092 * rs + 0.067;
    d.upper_arm = {0.0355 * rs, 0.264 * hs};
    d.elbow_joint_z = 0.264 * hs;
    d.forearm = {0.027 * rs, 0.234 * hs};
    d.wrist_joint_z = 0.027 * rs + 0.234 * hs;
    d.hand_radius = 0.0355 * rs;
    d.elbow_visual_radius = (0.0355 + 0.027) / 2 * rs;
    d.stomach_joint_z = 0.15 * hs;
    d.stomach = {0.11 * rs, 0.009};
    d.waist_joint_z = 0.15 / 2 * hs;
    d.hips = {0.127 * rs, 0.117};
    d.hips_capsule_z = 0.15 / 2 * hs;
    d.hip_joint_x = 0.0775 * rs + 0.0145;
    d.hip_joint_z = 0.15 / 2 * hs;
    d.thigh = {0.0775 * rs, 0.391 * hs};
    d.knee_joint_z = 0.391 * hs;
    d.shin = {0.045 * rs, 0.367 * hs};
    d.ankle_joint_z = 0.367 * hs + 0.045 / 2;
    d.foot = {0.045 * rs, 0.195 * hs};
    d.foot_capsule_y = 0.09;
    d.foot_capsule_z = 0.0225 * rs;
    d.head.semi_axes = Eigen::Vector3d(0.07, 0.09, 0.11);
    d.head_centre = Eigen::Vector3d(0.0, -0.015, 0.085);
    d.mouth = Eigen::Vector3d(0.0, -0.10, 0.03);
    d.face = {0.04, 0.125};
    d.face_centre = Eigen::Vector3d(0.0, -0.062, 0.0775);
    d.nose = {0.011, 0.03};
    d.nose_centre = Eigen::Vector3d(0.0, -0.1015, 0.065);
  }
  return d;
}

Eigen::Isometry3d frame(const Eigen::Vector3d& translation,
                        const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = translation;
  t.linear() = rotation;
  return t;
}

// PyBullet capsules lie along z; human_creation.py turns the torso ones to x (Euler (0, pi/2, 0))
// and the feet to y (Euler (pi/2, 0, 0)). Written exactly so no rounding noise reaches the URDF.
Eigen::Matrix3d rotation_y_quarter() {
  Eigen::Matrix3d r;
  r << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  return r;
}
Eigen::Matrix3d rotation_x_quarter() {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return r;
}
const Eigen::Matrix3d kAlongX = rotation_y_quarter();
const Eigen::Matrix3d kAlongY = rotation_x_quarter();

Shape shape(const std::string& name, Geometry geometry, const Eigen::Isometry3d& origin) {
  return Shape{name, geometry, origin, true};
}

/// Gives `link` `mass` as human_creation.py's createMultiBody does: every link's inertial frame
/// is its link frame (linkInertialFramePositions all zero), so the centre of mass sits at the
/// joint, not in the shape, and PyBullet takes the inertia of the box bounding `shape`.
void set_mass(Link& link, double mass, const Shape& shape) {
  link.mass = mass;
  link.com = Eigen::Vector3d::Zero();
  link.inertia = bounding_box_inertia(shape, mass);
}

class BodyBuilder {
 public:
  explicit BodyBuilder(const BodyParams& params) : d_(dimensions(params)) {
    body_.params = params;
    body_.total_mass = d_.mass;
    body_.links.resize(kNumJoints);
    body_.joints.resize(kNumJoints);
  }

  Body build() {
    const Shape chest = shape("chest", d_.chest, frame(Eigen::Vector3d::Zero(), kAlongX));
    body_.base.name = "chest";
    body_.base.shapes = {chest};
    set_mass(body_.base, 0.10 * d_.mass, chest);  // 0 in PyBullet when the base is static
    add_arm(+1);
    add_arm(-1);
    add_neck_and_head();
    add_waist();
    add_leg(+1);
    add_leg(-1);
    add_landmarks();
    add_bathing_targets();
    return std::move(body_);
  }

 private:
  /// Sets joint `index` (and names its link) as the reference's joint table does.
  void joint(int index, const std::string& name, int parent, const Eigen::Vector3d& origin,
             const Eigen::Vector3d& axis, double lower_deg, double upper_deg,
             const std::string& link_name = "") {
    Joint& j = body_.joints[index];
    j.name = name;
    j.type = JointType::kRevolute;
    j.parent = parent;
    j.origin = origin;
    j.axis = axis;
    j.lower = deg(lower_deg);
    j.upper = deg(upper_deg);
    body_.links[index].name = link_name.empty() ? name + "_link" : link_name;
  }

  /// Puts `s` on link `index`; with `fraction` > 0 the link gets that share of the total mass.
  void body_part(int index, const Shape& s, double fraction) {
    body_.links[index].shapes.push_back(s);
    if (fraction > 0.0) set_mass(body_.links[index], fraction * d_.mass, s);
  }

  // side: +1 right (joints 0-9, x < 0), -1 left (joints 10-19, x > 0).
  void add_arm(int side) {
    const bool right = side > 0;
    const int o = right ? 0 : 10;
    const std::string s = right ? "right_" : "left_";
    const double x = right ? -1.0 : 1.0;
    const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(),
                          ez = Eigen::Vector3d::UnitZ(), zero = Eigen::Vector3d::Zero();
    const Eigen::Vector3d pecs_offset(0, 0, d_.pecs_joint_z);
    // Limits in degrees from reference section 3.2; the left side mirrors y/z rotations.
    joint(o + 0, s + "pecs_x", kBaseLink, pecs_offset, ex, -10, 10);
    joint(o + 1, s + "pecs_y", o + 0, pecs_offset, ey, right ? -10 : -30, right ? 30 : 10);
    joint(o + 2, s + "pecs_z", o + 1, zero, ez, -35, 35, s + "pecs");
    joint(o + 3, s + "shoulder_x", o + 2, Eigen::Vector3d(x * d_.shoulder_joint_x, 0, 0), ey,
          right ? 5 : -198, right ? 198 : -5);
    joint(o + 4, s + "shoulder_y", o + 3, zero, ex, -188, 61);
    joint(o + 5, s + "shoulder_z", o + 4, zero, ez, -90, 90, s + "upperarm");
    joint(o + 6, s + "elbow", o + 5, Eigen::Vector3d(0, 0, -d_.elbow_joint_z), ex, -128, 0);
    joint(o + 7, s + "forearm", o + 6, zero, ez, -90, 90, s + "forearm");
    joint(o + 8, s + "wrist_x", o + 7, Eigen::Vector3d(0, 0, -d_.wrist_joint_z), ex, -81, 90);
    joint(o + 9, s + "wrist_y", o + 8, zero, ey, right ? -27 : -47, right ? 47 : 27, s + "hand");

    body_part(
        o + 2,
        shape(s + "pecs", d_.pecs, frame(Eigen::Vector3d(x * d_.pecs_capsule_x, 0, 0), kAlongX)),
        0.05);
    body_part(
        o + 5,
        shape(s + "upperarm", d_.upper_arm, frame(Eigen::Vector3d(0, 0, -d_.upper_arm.length / 2))),
        0.033);
    Shape elbow =
        shape(s + "elbow", Sphere{d_.elbow_visual_radius}, frame(Eigen::Vector3d(0, 0.01, 0)));
    elbow.collides = false;
    body_part(o + 6, elbow, 0.0);
    body_part(
        o + 7,
        shape(s + "forearm", d_.forearm, frame(Eigen::Vector3d(0, 0, -d_.forearm.length / 2))),
        0.019);
    body_part(
        o + 9,
        shape(s + "hand", Sphere{d_.hand_radius}, frame(Eigen::Vector3d(0, 0, -d_.hand_radius))),
        0.0065);
  }

  void add_neck_and_head() {
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    joint(joint::kNeck, "neck", kBaseLink, Eigen::Vector3d(0, 0, d_.neck_joint_z),
          Eigen::Vector3d::UnitX(), -10, 20, "neck");
    joint(joint::kHeadX, "head_x", joint::kNeck, Eigen::Vector3d(0, 0, d_.head_joint_z),
          Eigen::Vector3d::UnitX(), -50, 50);
    joint(joint::kHeadY, "head_y", joint::kHeadX, zero, Eigen::Vector3d::UnitY(), -34, 34);
    joint(joint::kHeadZ, "head_z", joint::kHeadY, zero, Eigen::Vector3d::UnitZ(), -70, 70, "head");
    body_part(link::kNeck, shape("neck", d_.neck, frame(Eigen::Vector3d(0, 0, d_.neck_capsule_z))),
              0.01);
    body_part(link::kHead, shape("head", d_.head, frame(d_.head_centre)), 0.07);
    body_part(link::kHead, shape("face", d_.face, frame(d_.face_centre)), 0.0);
    body_part(link::kHead, shape("nose", d_.nose, frame(d_.nose_centre)), 0.0);
  }

  void add_waist() {
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    Joint& fixed = body_.joints[joint::kStomachFixed];
    fixed.name = "stomach_fixed";
    fixed.type = JointType::kFixed;
    fixed.parent = kBaseLink;
    fixed.origin = Eigen::Vector3d(0, 0, -d_.stomach_joint_z);
    body_.links[link::kStomach].name = "stomach";
    joint(joint::kWaistX, "waist_x", link::kStomach, Eigen::Vector3d(0, 0, -d_.waist_joint_z),
          Eigen::Vector3d::UnitX(), -75, 30);
    joint(joint::kWaistY, "waist_y", joint::kWaistX, zero, Eigen::Vector3d::UnitY(), -30, 30);
    joint(joint::kWaistZ, "waist_z", joint::kWaistY, zero, Eigen::Vector3d::UnitZ(), -30, 30,
          "hips");
    body_part(link::kStomach, shape("stomach", d_.stomach, frame(zero, kAlongX)), 0.0);
    const Shape hips =
        shape("hips", d_.hips, frame(Eigen::Vector3d(0, 0, -d_.hips_capsule_z), kAlongX));
    body_part(link::kHips, hips, 0.14);
    // Link 26 carries 13 % of the mass but no shape: PyBullet puts that mass at its origin (the
    // hips' origin at waist_z = 0) with no inertia of its own.
    body_.links[joint::kWaistY].mass = 0.13 * d_.mass;
  }

  // side: +1 right (joints 28-34), -1 left (joints 35-41).
  void add_leg(int side) {
    const bool right = side > 0;
    const int o = right ? 28 : 35;
    const std::string s = right ? "right_" : "left_";
    const double x = right ? -1.0 : 1.0;
    const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(),
                          ez = Eigen::Vector3d::UnitZ(), zero = Eigen::Vector3d::Zero();
    joint(o + 0, s + "hip_x", link::kHips, Eigen::Vector3d(x * d_.hip_joint_x, 0, -d_.hip_joint_z),
          ex, -127, 30);
    joint(o + 1, s + "hip_y", o + 0, zero, ey, right ? -40 : -45, right ? 45 : 40);
    joint(o + 2, s + "hip_z", o + 1, zero, ez, right ? -45 : -40, right ? 40 : 45, s + "thigh");
    joint(o + 3, s + "knee", o + 2, Eigen::Vector3d(0, 0, -d_.knee_joint_z), ex, 0, 130,
          s + "shin");
    joint(o + 4, s + "ankle_x", o + 3, Eigen::Vector3d(0, 0, -d_.ankle_joint_z), ex, -35, 38);
    joint(o + 5, s + "ankle_y", o + 4, zero, ey, right ? -23 : -24, right ? 24 : 23);
    joint(o + 6, s + "ankle_z", o + 5, zero, ez, right ? -43 : -35, right ? 35 : 43, s + "foot");
    body_part(o + 2,
              shape(s + "thigh", d_.thigh, frame(Eigen::Vector3d(0, 0, -d_.thigh.length / 2))),
              0.105);
    body_part(o + 3, shape(s + "shin", d_.shin, frame(Eigen::Vector3d(0, 0, -d_.shin.length / 2))),
              0.0475);
    body_part(o + 6,
              shape(s + "foot", d_.foot,
                    frame(Eigen::Vector3d(0, -d_.foot_capsule_y, -d_.foot_capsule_z), kAlongY)),
              0.014);
  }

  void add_landmarks() {
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    body_.landmarks = {
        {Landmark::kChest, kBaseLink, zero},
        {Landmark::kHead, link::kHead, zero},
        {Landmark::kMouth, link::kHead, d_.mouth},
        {Landmark::kStomach, link::kStomach, zero},
        {Landmark::kWaist, link::kHips, zero},
        {Landmark::kRightShoulder, link::kRightUpperArm, zero},
        {Landmark::kRightElbow, link::kRightForearm, zero},
        {Landmark::kRightWrist, link::kRightHand, zero},
    };
  }

  void add_bathing_targets() {
    for (const auto& [link_index, capsule] : {std::pair{link::kRightUpperArm, d_.upper_arm},
                                              std::pair{link::kRightForearm, d_.forearm}}) {
      for (const Eigen::Vector3d& p :
           capsule_surface_points(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -capsule.length),
                                  capsule.radius, kTargetSpacing)) {
        body_.bathing_targets.push_back({link_index, p});
      }
    }
  }

  Dimensions d_;
  Body body_;
};

}  // namespace

const char* to_string(Landmark landmark) {
  switch (landmark) {
    case Landmark::kChest:
      return "chest";
    case Landmark::kHead:
      return "head";
    case Landmark::kMouth:
      return "mouth";
    case Landmark::kStomach:
      return "stomach";
    case Landmark::kWaist:
      return "waist";
    case Landmark::kRightShoulder:
      return "right_shoulder";
    case Landmark::kRightElbow:
      return "right_elbow";
    case Landmark::kRightWrist:
      return "right_wrist";
  }
  return "unknown";
}

int Body::joint_index(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
    if (joints[i].name == name) return i;
  }
  throw std::invalid_argument("human_model::Body: no joint named '" + name + "'");
}

int Body::link_index(const std::string& name) const {
  if (name == base.name) return kBaseLink;
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    if (links[i].name == name) return i;
  }
  throw std::invalid_argument("human_model::Body: no link named '" + name + "'");
}

Body build_body(const BodyParams& params) {
  params.validate();
  return BodyBuilder(params).build();
}

}  // namespace human_model
