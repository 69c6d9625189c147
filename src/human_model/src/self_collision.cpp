#include "human_model/self_collision.hpp"

#include "human_model/joint_index.hpp"

namespace human_model {
namespace {

bool in(int link, int first, int last) {
  return link >= first && link <= last;
}

/// The pairs human_creation.py enables, with `a` the limb link.
bool enabled_from(int a, int b) {
  const int last = kNumJoints - 1;
  if (in(a, 3, 9)) return b == kBaseLink || in(b, 10, last);
  if (in(a, 13, 19)) return in(b, kBaseLink, 9) || in(b, 20, last);
  if (in(a, 28, 34)) return in(b, kBaseLink, 23) || in(b, 35, last);
  if (in(a, 35, last)) return in(b, kBaseLink, 23) || in(b, 28, 34);
  return false;
}

}  // namespace

bool self_collision_enabled(int link_a, int link_b) {
  return enabled_from(link_a, link_b) || enabled_from(link_b, link_a);
}

}  // namespace human_model
