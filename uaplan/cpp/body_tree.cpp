// Twin of body_tree.py (see body_tree.hpp).
#include "body_tree.hpp"

#include <iostream>
#include <memory>

#include <boost/optional.hpp>
#include <pinocchio/multibody.hpp>

#if defined(UAPLAN_WITH_URDF_READER) && PINOCCHIO_VERSION_AT_LEAST(4, 0, 0)
  // Only the visitor of Pinocchio's URDF parser: its public header also includes urdfdom's,
  // which the pin wheel does not ship; the parse itself is libpinocchio_parsers'.
  #include <pinocchio/parsers/config.hpp>
  #include <pinocchio/src/parsers/scalar-model.hxx>
namespace urdf {
class ModelInterface;
}
namespace pinocchio {
namespace urdf {
typedef double urdf_scalar_type;
}
}  // namespace pinocchio
  #include <pinocchio/src/parsers/urdf/model.hxx>
  #define UAPLAN_URDF_READER 1
#endif

namespace uaplan {

bool has_urdf_reader() {
#ifdef UAPLAN_URDF_READER
  return true;
#else
  return false;
#endif
}

namespace {

Matrix homogeneous(const pinocchio::SE3& placement) {
  Matrix out = placement.toHomogeneousMatrix();
  return out;
}

const char* frame_type(pinocchio::FrameType type) {
  switch (type) {
    case pinocchio::OP_FRAME: return "OP_FRAME";
    case pinocchio::JOINT: return "JOINT";
    case pinocchio::FIXED_JOINT: return "FIXED_JOINT";
    case pinocchio::BODY: return "BODY";
    case pinocchio::SENSOR: return "SENSOR";
  }
  return "OTHER";
}

// The axis of a one-degree-of-freedom joint: stored by the *Unaligned joints, the last letter
// of the others' names (RZ, PX, RUBY), as uaplan's kernel.py reads it from a Python model.
Eigen::Vector3d joint_axis(const pinocchio::Model::JointModel& joint) {
  const std::string name = joint.shortname();
  if (const auto* r = boost::get<pinocchio::JointModelRevoluteUnaligned>(&joint.toVariant())) return r->axis;
  if (const auto* p = boost::get<pinocchio::JointModelPrismaticUnaligned>(&joint.toVariant())) return p->axis;
  if (const auto* c = boost::get<pinocchio::JointModelRevoluteUnboundedUnaligned>(&joint.toVariant()))
    return c->axis;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  if (joint.nv() == 1 && !name.empty()) {
    const char last = name.back();
    if (last == 'X') axis[0] = 1.0;
    if (last == 'Y') axis[1] = 1.0;
    if (last == 'Z') axis[2] = 1.0;
  }
  return axis;
}

}  // namespace

BodyTreeArrays read_urdf(const std::string& xml) {
#ifndef UAPLAN_URDF_READER
  (void)xml;
  throw std::invalid_argument("this kernel was built without the URDF reader (Pinocchio < 4)");
#else
  pinocchio::Model model;
  {
    pinocchio::urdf::details::UrdfVisitor visitor(model);
    pinocchio::urdf::details::parseRootTreeFromXML(xml, visitor, boost::none, boost::none, false);
  }
  BodyTreeArrays out;
  const int joints = static_cast<int>(model.njoints) - 1;
  out.masses.resize(joints);
  out.levers.resize(joints, 3);
  out.axes.resize(joints, 3);
  for (int k = 0; k < joints; ++k) {
    const auto j = static_cast<pinocchio::JointIndex>(k + 1);
    const auto& joint = model.joints[j];
    out.names.push_back(model.names[j]);
    out.shortnames.push_back(joint.shortname());
    out.nq.push_back(joint.nq());
    out.nv.push_back(joint.nv());
    out.idx_q.push_back(joint.idx_q());
    out.idx_v.push_back(joint.idx_v());
    out.parents.push_back(static_cast<int>(model.parents[j]));
    out.placements.push_back(homogeneous(model.jointPlacements[j]));
    const auto& inertia = model.inertias[j];
    out.masses[k] = inertia.mass();
    out.levers.row(k) = inertia.lever().transpose();
    out.rotational_inertias.push_back(inertia.inertia().matrix());
    out.axes.row(k) = joint_axis(joint).transpose();
  }
  out.damping = model.damping;
  out.armature = model.armature;
  out.rotor_inertia = model.rotorInertia;
  out.lower = model.lowerPositionLimit;
  out.upper = model.upperPositionLimit;
  out.velocity = model.velocityLimit;
  out.effort = model.effortLimit;
  out.gravity = model.gravity.linear();
  for (const auto& frame : model.frames) {
    out.frame_names.push_back(frame.name);
    out.frame_types.push_back(frame_type(frame.type));
    out.frame_parents.push_back(static_cast<int>(frame.parentJoint));
    out.frame_placements.push_back(homogeneous(frame.placement));
  }
  return out;
#endif
}

}  // namespace uaplan
