#pragma once
// Which pairs of the body's own links may collide (human_creation.py): everything is filtered
// out except right arm (links 3-9) vs base and links 10-41; left arm (13-19) vs base, 0-9 and
// 20-41; right leg (28-34) vs base, 0-23 and 35-41; left leg (35-41) vs base, 0-23 and 28-34.
namespace human_model {

/// Symmetric; links are PyBullet indices with kBaseLink (-1) for the chest.
bool self_collision_enabled(int link_a, int link_b);

}  // namespace human_model
