// Pinocchio's C++ RNEA on the seed's SCARA, timed the way benches/dynamics.rs
// times scara's: the same robot, 1024 random states cycled through, ns per call.
// Build and run with benches/pinocchio/run (it uses the `pin` wheel's headers).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

using namespace pinocchio;

int main(int argc, char** argv) {
  Model model;
  const double pi = 3.14159265358979323846;
  // Thin rods of 1 kg and 1 m along x, centre at the middle; the quill a rod along z.
  const Inertia arm(1.0, Eigen::Vector3d(0.5, 0, 0), Symmetric3(0.0, 0, 0, 1.0 / 12, 0, 1.0 / 12));
  const Inertia quill(0.5, Eigen::Vector3d::Zero(), Symmetric3(0.5 / 12, 0, 0.5 / 12, 0, 0, 0.0));
  JointIndex j1 = model.addJoint(0, JointModelRZ(), SE3::Identity(), "j1");
  model.appendBodyToJoint(j1, arm);
  SE3 elbow(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitX()).toRotationMatrix(), Eigen::Vector3d(1, 0, 0));
  JointIndex j2 = model.addJoint(j1, JointModelRZ(), elbow, "j2");
  model.appendBodyToJoint(j2, arm);
  JointIndex j3 = model.addJoint(j2, JointModelPZ(), SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0)), "j3");
  model.appendBodyToJoint(j3, quill);
  Data data(model);

  Eigen::VectorXd q(3), v(3), a(3);
  q << 0, 0, 0.5;
  v << 0.5, 0.25, 0.125;
  a << 1, 1, 1;
  const Eigen::VectorXd seed = rnea(model, data, q, v, a);
  std::printf("seed state: tau = %.15f %.15f %.15f\n", seed[0], seed[1], seed[2]);

  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<Eigen::VectorXd> qs, vs, as;
  for (int k = 0; k < 1024; ++k) {
    qs.push_back(Eigen::VectorXd::NullaryExpr(3, [&]() { return u(rng); }));
    vs.push_back(Eigen::VectorXd::NullaryExpr(3, [&]() { return u(rng); }));
    as.push_back(Eigen::VectorXd::NullaryExpr(3, [&]() { return u(rng); }));
  }
  const int calls = argc > 1 ? std::atoi(argv[1]) : 2000000;
  const int runs = argc > 2 ? std::atoi(argv[2]) : 7;
  double best = 1e30, sink = 0;
  for (int rep = 0; rep < runs; ++rep) {
    auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < calls; ++k) {
      const int s = k & 1023;
      sink += rnea(model, data, qs[s], vs[s], as[s])[0];
    }
    auto ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / calls;
    if (ns < best) best = ns;
  }
  std::printf("pinocchio rnea/scara: %.1f ns per call (best of %d runs of %d calls; checksum %g)\n", best, runs, calls, sink);
}
