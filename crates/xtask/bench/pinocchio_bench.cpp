// Pinocchio's planar n-link arm, for `cargo xtask bench-anchors`: the same links as the
// project's criterion benchmark (crates/power-assist/benches/arm.rs), revolute joints about z,
// link i+1's joint at (L, 0, 0) in link i's frame, gravity along -y.
//
// usage: pinocchio_bench N L M COM I G q1..qN qd1..qdN qdd1..qddN tau1..tauN
// prints: "rnea" and N torques at (q, qd, qdd); "aba" and N accelerations at (q, qd, tau);
// then "ns_aba X" and "ns_rnea Y", the best over 7 rounds of the mean time per call.
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace pin = pinocchio;

template <class F> double best_ns_per_call(F f) {
  const int calls = 200000;
  double best = 1e300;
  for (int round = 0; round < 7; ++round) {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f();
    auto t1 = std::chrono::steady_clock::now();
    double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / calls;
    if (ns < best) best = ns;
  }
  return best;
}

int main(int argc, char **argv) {
  if (argc < 7) return 2;
  const int n = std::atoi(argv[1]);
  const double len = std::atof(argv[2]), mass = std::atof(argv[3]), com = std::atof(argv[4]),
               inertia = std::atof(argv[5]), g = std::atof(argv[6]);
  if (n < 1 || n > 6 || argc != 7 + 4 * n) return 2;
  pin::Model model;
  model.gravity.linear(Eigen::Vector3d(0.0, -g, 0.0));
  pin::JointIndex parent = 0;
  for (int i = 0; i < n; ++i) {
    pin::SE3 placement = pin::SE3::Identity();
    if (i > 0) placement.translation() = Eigen::Vector3d(len, 0.0, 0.0);
    parent = model.addJoint(parent, pin::JointModelRZ(), placement, "joint" + std::to_string(i));
    Eigen::Matrix3d rot_inertia = inertia * Eigen::Matrix3d::Identity();
    model.appendBodyToJoint(parent, pin::Inertia(mass, Eigen::Vector3d(com, 0.0, 0.0), rot_inertia));
  }
  pin::Data data(model);
  Eigen::VectorXd q(n), v(n), a(n), tau(n);
  for (int i = 0; i < n; ++i) {
    q[i] = std::atof(argv[7 + i]);
    v[i] = std::atof(argv[7 + n + i]);
    a[i] = std::atof(argv[7 + 2 * n + i]);
    tau[i] = std::atof(argv[7 + 3 * n + i]);
  }
  const Eigen::VectorXd t = pin::rnea(model, data, q, v, a);
  std::printf("rnea");
  for (int i = 0; i < n; ++i) std::printf(" %.17g", t[i]);
  const Eigen::VectorXd acc = pin::aba(model, data, q, v, tau);
  std::printf("\naba");
  for (int i = 0; i < n; ++i) std::printf(" %.17g", acc[i]);
  double sink = 0.0;
  const double ns_aba = best_ns_per_call([&] {
    pin::aba(model, data, q, v, tau);
    sink += data.ddq[0];
  });
  const double ns_rnea = best_ns_per_call([&] {
    pin::rnea(model, data, q, v, a);
    sink += data.tau[0];
  });
  std::printf("\nns_aba %.2f\nns_rnea %.2f\nsink %g\n", ns_aba, ns_rnea, sink);
  return 0;
}
