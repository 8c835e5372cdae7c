// Twin of body_tree.py: a URDF read by Pinocchio's own parser (libpinocchio_parsers), run from
// C++ so that a plain solve needs none of Pinocchio's Python bindings (importing them costs
// about 0.09 s of a 0.3 s uaplan process), returned as the arrays uaplan's BodyTree holds.
#pragma once

#include <string>
#include <vector>

#include "common.hpp"

namespace uaplan {

// Whether this kernel was built with the URDF reader (Pinocchio >= 4, whose parser library
// exports the visitor interface read_urdf uses).
bool has_urdf_reader();

// Pinocchio's model of a URDF document, joint by joint (joint 0, the universe, left out) and
// frame by frame: what BodyTree.from_model reads of a pinocchio.Model.
struct BodyTreeArrays {
  std::vector<std::string> names, shortnames;
  std::vector<int> nq, nv, idx_q, idx_v, parents;
  std::vector<Matrix> placements, rotational_inertias;
  Vector masses;
  Matrix levers, axes;
  Vector damping, armature, rotor_inertia, lower, upper, velocity, effort, gravity;
  std::vector<std::string> frame_names, frame_types;
  std::vector<int> frame_parents;
  std::vector<Matrix> frame_placements;
};

// Throws std::invalid_argument where Pinocchio cannot parse the document (urdfdom prints why on
// standard error) or where the kernel was built without the reader.
BodyTreeArrays read_urdf(const std::string& xml);

}  // namespace uaplan
