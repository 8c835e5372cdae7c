// The floor under one RK stage with sensitivities: the three Pinocchio calls it needs (crba,
// rnea, computeRNEADerivatives), timed in C++ without any Python in between, on two-joint chains
// shaped like PR-bar and RR-bar (the cost of these algorithms does not depend on the inertia
// values, only on the joint types and the tree).  Build and run (about a minute to compile; the
// headers are the pin wheel's, as for uaplan's kernel):
//
//   P=$(python -c "import cmeel, os; print(os.path.join(cmeel.__path__[0] + '.prefix', 'include'))")
//   g++ -std=c++17 -O3 -DNDEBUG -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_MPL_LIMIT_LIST_SIZE=30 \
//       -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -I$P -I$P/eigen3 \
//       benchmarks/pinocchio_floor.cpp -o /tmp/pinocchio_floor && /tmp/pinocchio_floor
#include <chrono>
#include <iostream>

#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>

using namespace pinocchio;

template <class F>
double microseconds(F f, int repeats = 200000) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) f(i);
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / repeats;
}

void report(Model& model, const char* name) {
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nq, 0.3), v = Eigen::VectorXd::Constant(model.nv, 0.2),
                  a = Eigen::VectorXd::Constant(model.nv, 0.1);
  double sink = 0.0;  // keeps the calls from being optimized away
  const double crba_us = microseconds([&](int i) { q[0] = 1e-7 * i; crba(model, data, q); sink += data.M(0, 0); });
  const double rnea_us = microseconds([&](int i) { q[0] = 1e-7 * i; rnea(model, data, q, v, a); sink += data.tau[0]; });
  const double drnea_us = microseconds([&](int i) {
    q[0] = 1e-7 * i;
    computeRNEADerivatives(model, data, q, v, a);
    sink += data.dtau_dq(0, 0);
  });
  std::cout << name << ": crba " << crba_us << " us, rnea " << rnea_us << " us, computeRNEADerivatives " << drnea_us
            << " us, together " << crba_us + rnea_us + drnea_us << " us" << (sink == 0.123 ? " " : "") << std::endl;
}

int main() {
  const Inertia body(1.0, Eigen::Vector3d(0, 0, -0.5), Eigen::Matrix3d::Identity() * 0.01);
  const SE3 link(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0));
  Model pr;  // as uaplan's kernel builds it: unaligned joint types
  JointIndex cart = pr.addJoint(0, JointModelPrismaticUnaligned(Eigen::Vector3d(1, 0, 0)), SE3::Identity(), "cart");
  pr.appendBodyToJoint(cart, body);
  JointIndex pendulum = pr.addJoint(cart, JointModelRevoluteUnaligned(Eigen::Vector3d(0, -1, 0)), SE3::Identity(), "pendulum");
  pr.appendBodyToJoint(pendulum, body);
  report(pr, "PR-bar-like chain");
  Model rr;
  JointIndex shoulder = rr.addJoint(0, JointModelRevoluteUnaligned(Eigen::Vector3d(0, 0, 1)), SE3::Identity(), "shoulder");
  rr.appendBodyToJoint(shoulder, body);
  JointIndex elbow = rr.addJoint(shoulder, JointModelRevoluteUnaligned(Eigen::Vector3d(0, 0, 1)), link, "elbow");
  rr.appendBodyToJoint(elbow, body);
  report(rr, "RR-bar-like chain");
}
