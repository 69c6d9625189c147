#pragma once
// jaco_model: robot description (URDF via urdfdom, meshes via assimp) and kinematics on Eigen.

// ---- description -------------------------------------------------------------------------
#include "jaco_model/asset_paths.hpp"
#include "jaco_model/jaco.hpp"
#include "jaco_model/model.hpp"
#include "jaco_model/sample_models.hpp"
#include "jaco_model/urdf_loader.hpp"

// ---- meshes ------------------------------------------------------------------------------
#include "jaco_model/mesh.hpp"
#include "jaco_model/mesh_io.hpp"
#include "jaco_model/parametric_mesh.hpp"

// ---- kinematics --------------------------------------------------------------------------
#include "jaco_model/data.hpp"
#include "jaco_model/forward_kinematics.hpp"
#include "jaco_model/inverse_kinematics.hpp"
#include "jaco_model/jacobian.hpp"
#include "jaco_model/manipulability.hpp"
#include "jaco_model/random_configuration.hpp"
