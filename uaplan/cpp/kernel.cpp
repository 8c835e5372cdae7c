// Twin of kernel.py: the Python module uaplan._kernel, binding the compiled kernel's concepts
// (one file each: control_system, penalty, costs, bases, end_point_map, dop853, body_tree).
//
// The kind codes that cross the boundary are defined once, in the concepts' headers, and exported
// here by the names uaplan uses (JOINT_KINDS, BOUND_KINDS, COST_KINDS, BASIS_KINDS); kernel.py
// maps names through them and checks them at import.  An unknown code raises.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bases.hpp"
#include "body_tree.hpp"
#include "control_system.hpp"
#include "costs.hpp"
#include "dop853.hpp"
#include "end_point_map.hpp"
#include "penalty.hpp"

namespace py = pybind11;

namespace uaplan {

void check_signals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

namespace {

// The Python-facing kernel of one robot: its control system and the loops over it.
class Kernel {
 public:
  Kernel(const std::vector<int>& kinds, const Matrix& axes, const std::vector<int>& parents,
         const std::vector<Matrix>& placements, const Vector& masses, const Matrix& levers,
         const std::vector<Matrix>& rotational_inertias, const Vector& gravity, const Vector& damping,
         const IndexVector& idx_a, const IndexVector& idx_b, const IndexVector& pos_in_x,
         const IndexVector& vel_in_x, const IndexVector& idx_q)
      : system_(kinds, axes, parents, placements, masses, levers, rotational_inertias, gravity, damping, idx_a,
                idx_b, pos_in_x, vel_in_x, idx_q) {}

  // (X, S or None, x_pen(T), J(T), d x_pen or None, d J or None): see EndPointMap._integrate.
  py::tuple integrate(const Matrix& U, const Matrix& phi, const Matrix& a, const Vector& b, double h,
                      const Vector& x0, const std::vector<int>& bound_kinds, const IndexVector& bound_index,
                      const Vector& lower, const Vector& upper, double beta, const std::vector<int>& cost_kinds,
                      const std::vector<Vector>& cost_weights, bool jacobian, bool state_sensitivity,
                      double horizon_rate) {
    const Penalty penalty(bound_kinds, bound_index, lower, upper, beta);
    const Costs costs(cost_kinds, cost_weights, system_.control_dim());
    const Integration r = uaplan::integrate(system_, U, phi, a, b, h, x0, penalty, costs, jacobian,
                                            state_sensitivity, horizon_rate);
    if (!jacobian) return py::make_tuple(r.X, py::none(), r.penalty, r.costs, py::none(), py::none());
    return py::make_tuple(r.X, r.S, r.penalty, r.costs, r.dpenalty, r.dcosts);
  }

  // (X samples, x(T) or None, tau samples or None, evaluations, message or None when it reached T).
  py::tuple resimulate(const Matrix& C, int basis_kind, const Vector& basis_params, double T, const Vector& x0,
                       double rtol, double atol, const Vector& samples, const Matrix& A, const Vector& Bw,
                       const Vector& Cn, const Vector& E3, const Vector& E5, const Matrix& D, bool torque,
                       long max_steps, double max_seconds) {
    const Resimulation r = uaplan::resimulate(system_, C, basis_kind, basis_params, T, x0, rtol, atol, samples, A,
                                              Bw, Cn, E3, E5, D, torque, max_steps, max_seconds);
    if (!r.failure.empty()) return py::make_tuple(r.X, py::none(), py::none(), r.evaluations, r.failure);
    py::object tau = torque ? py::object(py::cast(r.tau)) : py::object(py::none());
    return py::make_tuple(r.X, r.end, tau, r.evaluations, py::none());
  }

  // The torques tau of (3) at the rows of X and U (a result's samples: one call, not one per row).
  Matrix torques(const Matrix& X, const Matrix& U) {
    if (X.rows() != U.rows() || X.cols() != system_.state_dim() || U.cols() != system_.control_dim())
      throw std::invalid_argument("torques: X (K, 2n) and U (K, m) expected");
    Matrix tau(X.rows(), system_.control_dim());
    Vector dx(system_.state_dim());
    for (Index k = 0; k < X.rows(); ++k) {
      system_.dynamics(X.row(k).transpose(), U.row(k).transpose(), dx, false, true);
      tau.row(k) = system_.tau().transpose();
    }
    return tau;
  }

  // x' = f(x) + G(x) u at one state (for the spot checks, kernel.py).
  Vector derivative(const Vector& x, const Vector& u) {
    Vector dx(system_.state_dim());
    system_.dynamics(x, u, dx, false, false);
    return dx;
  }

  // x' at one state by Pinocchio's ABA fed the torques (3): the self-check of derivative().
  Vector articulated_derivative(const Vector& x, const Vector& u) { return system_.articulated_dynamics(x, u); }

  // M(q) at the configuration of state x.
  Matrix mass_matrix(const Vector& x) { return system_.mass_matrix(x); }

 private:
  ControlSystem system_;
};

// A URDF document as BodyTree's fields (body_tree.py), by Pinocchio's parser.
py::dict urdf_fields(const std::string& xml) {
  const BodyTreeArrays t = uaplan::read_urdf(xml);
  py::dict out;
  out["names"] = t.names;
  out["shortnames"] = t.shortnames;
  out["nq"] = t.nq;
  out["nv"] = t.nv;
  out["idx_q"] = t.idx_q;
  out["idx_v"] = t.idx_v;
  out["parents"] = t.parents;
  out["placements"] = t.placements;
  out["masses"] = t.masses;
  out["levers"] = t.levers;
  out["rotational_inertias"] = t.rotational_inertias;
  out["axes"] = t.axes;
  out["damping"] = t.damping;
  out["armature"] = t.armature;
  out["rotor_inertia"] = t.rotor_inertia;
  out["lower"] = t.lower;
  out["upper"] = t.upper;
  out["velocity"] = t.velocity;
  out["effort"] = t.effort;
  out["gravity"] = t.gravity;
  out["frame_names"] = t.frame_names;
  out["frame_types"] = t.frame_types;
  out["frame_parents"] = t.frame_parents;
  out["frame_placements"] = t.frame_placements;
  return out;
}

}  // namespace
}  // namespace uaplan

PYBIND11_MODULE(_kernel, module) {
  using namespace uaplan;
  module.doc() = "Compiled end-point map of uaplan (see end_point_map.py for the reference kernel).";
  py::dict joints, bounds, costs, bases;
  joints["revolute"] = int(REVOLUTE);
  joints["prismatic"] = int(PRISMATIC);
  joints["continuous"] = int(CONTINUOUS);
  bounds["state"] = int(STATE);
  bounds["control"] = int(CONTROL);
  bounds["torque"] = int(TORQUE);
  costs["state_squared"] = int(STATE_SQUARED);
  costs["control_effort"] = int(CONTROL_EFFORT);
  costs["torque_effort"] = int(TORQUE_EFFORT);
  costs["duration"] = int(DURATION);
  bases["fourier"] = int(FOURIER);
  bases["legendre"] = int(LEGENDRE);
  bases["bspline"] = int(BSPLINE);
  module.attr("JOINT_KINDS") = joints;
  module.attr("BOUND_KINDS") = bounds;
  module.attr("COST_KINDS") = costs;
  module.attr("BASIS_KINDS") = bases;
  // The version of the module's interface, checked by kernel.py (2: integrate()'s horizon_rate;
  // 3: read_urdf, articulated_derivative and mass_matrix).
  module.attr("ABI") = 3;
  py::class_<Kernel>(module, "Kernel")
      .def(py::init<const std::vector<int>&, const Matrix&, const std::vector<int>&, const std::vector<Matrix>&,
                    const Vector&, const Matrix&, const std::vector<Matrix>&, const Vector&, const Vector&,
                    const IndexVector&, const IndexVector&, const IndexVector&, const IndexVector&,
                    const IndexVector&>())
      .def("integrate", &Kernel::integrate)
      .def("resimulate", &Kernel::resimulate)
      .def("torques", &Kernel::torques)
      .def("derivative", &Kernel::derivative)
      .def("articulated_derivative", &Kernel::articulated_derivative)
      .def("mass_matrix", &Kernel::mass_matrix);
  module.attr("HAS_URDF_READER") = has_urdf_reader();
  module.def("read_urdf", &urdf_fields);
}
