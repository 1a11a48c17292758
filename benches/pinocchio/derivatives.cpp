// Pinocchio's C++ rnea, computeRNEADerivatives, aba, computeABADerivatives
// and crba on the robots of benches/derivatives.rs (the seed's SCARA, the
// Puma 560 and the 7-axis Panda-like arm), timed as Criterion times scara's:
// 1024 random states in (-3, 3) cycled through, ns per call, best of 7 runs.
// (The states are drawn by std::mt19937_64, not by Rust's StdRng: the same
// distribution, not the same numbers.) Build and run with benches/pinocchio/run.
#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

using namespace pinocchio;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

static const double pi = 3.14159265358979323846;

static SE3 rot_x(double a) { return SE3(AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(), Vector3d::Zero()); }
static SE3 trans(double x, double y, double z) { return SE3(Matrix3d::Identity(), Vector3d(x, y, z)); }

static Model scara() {
  Model model;
  const Inertia arm(1.0, Vector3d(0.5, 0, 0), Symmetric3(0.0, 0, 0, 1.0 / 12, 0, 1.0 / 12));
  const Inertia quill(0.5, Vector3d::Zero(), Symmetric3(0.5 / 12, 0, 0.5 / 12, 0, 0, 0.0));
  JointIndex j1 = model.addJoint(0, JointModelRZ(), SE3::Identity(), "j1");
  model.appendBodyToJoint(j1, arm);
  JointIndex j2 = model.addJoint(j1, JointModelRZ(), SE3(rot_x(pi).rotation(), Vector3d(1, 0, 0)), "j2");
  model.appendBodyToJoint(j2, arm);
  JointIndex j3 = model.addJoint(j2, JointModelPZ(), trans(1, 0, 0), "j3");
  model.appendBodyToJoint(j3, quill);
  return model;
}

// Standard DH: joint i sits at the previous link frame Tx(a) Rx(alpha), then
// Tz(d); link i's inertia is given in DH frame i, at Tx(a_i) Rx(alpha_i).
static Model puma560() {
  struct Row { double d, a, alpha, m, c[3], I[3]; };
  const Row rows[6] = {
      {0, 0, pi / 2, 0, {0, 0, 0}, {0, 0.35, 0}},
      {0, 0.4318, 0, 17.4, {-0.3638, 0.006, 0.2275}, {0.13, 0.524, 0.539}},
      {0.15005, 0.0203, -pi / 2, 4.8, {-0.0203, -0.0141, 0.070}, {0.066, 0.086, 0.0125}},
      {0.4318, 0, pi / 2, 0.82, {0, 0.019, 0}, {1.8e-3, 1.3e-3, 1.8e-3}},
      {0, 0, -pi / 2, 0.34, {0, 0, 0}, {0.3e-3, 0.4e-3, 0.3e-3}},
      {0, 0, 0, 0.09, {0, 0, 0.032}, {0.15e-3, 0.15e-3, 0.04e-3}},
  };
  Model model;
  JointIndex parent = 0;
  SE3 previous = SE3::Identity();
  for (int i = 0; i < 6; ++i) {
    const Row& r = rows[i];
    parent = model.addJoint(parent, JointModelRZ(), previous * trans(0, 0, r.d), "j" + std::to_string(i + 1));
    const SE3 link_frame = trans(r.a, 0, 0) * rot_x(r.alpha);
    const Inertia body(r.m, Vector3d(r.c[0], r.c[1], r.c[2]), Symmetric3(r.I[0], 0, r.I[1], 0, 0, r.I[2]));
    model.appendBodyToJoint(parent, body, link_frame);
    previous = link_frame;
  }
  return model;
}

// Modified DH: joint i at Rx(alpha) Tx(a) Tz(d); the links of benches/derivatives.rs's arm7.
static Model arm7() {
  const double table[7][3] = {{0, 0, 0.333},         {-pi / 2, 0, 0},      {pi / 2, 0, 0.316},
                              {pi / 2, 0.0825, 0},   {-pi / 2, -0.0825, 0.384}, {pi / 2, 0, 0},
                              {pi / 2, 0.088, 0.107}};
  Model model;
  JointIndex parent = 0;
  for (int i = 0; i < 7; ++i) {
    const SE3 placement = rot_x(table[i][0]) * trans(table[i][1], 0, 0) * trans(0, 0, table[i][2]);
    parent = model.addJoint(parent, JointModelRZ(), placement, "j" + std::to_string(i + 1));
    const Inertia body(3.0 - 0.3 * i, Vector3d(0.01, -0.02, 0.05), Symmetric3(0.02, 0, 0.03, 0, 0, 0.01));
    model.appendBodyToJoint(parent, body);
  }
  return model;
}

static double best_ns(const std::function<double(int)>& call, int calls) {
  double best = 1e30, sink = 0;
  for (int rep = 0; rep < 7; ++rep) {
    auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < calls; ++k) sink += call(k & 1023);
    auto ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / calls;
    if (ns < best) best = ns;
  }
  if (sink == 12345.678) std::printf("!");
  return best;
}

static void bench(const char* name, const Model& model, int calls) {
  Data data(model);
  const int n = model.nv;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<Eigen::VectorXd> qs, vs, as;
  for (int k = 0; k < 1024; ++k) {
    qs.push_back(Eigen::VectorXd::NullaryExpr(n, [&]() { return u(rng); }));
    vs.push_back(Eigen::VectorXd::NullaryExpr(n, [&]() { return u(rng); }));
    as.push_back(Eigen::VectorXd::NullaryExpr(n, [&]() { return u(rng); }));
  }
  std::printf("%-8s rnea                     %8.1f ns\n", name,
              best_ns([&](int s) { return rnea(model, data, qs[s], vs[s], as[s])[0]; }, calls));
  std::printf("%-8s computeRNEADerivatives   %8.1f ns\n", name, best_ns([&](int s) {
                computeRNEADerivatives(model, data, qs[s], vs[s], as[s]);
                return data.dtau_dq(0, 0);
              }, calls / 4));
  std::printf("%-8s aba                      %8.1f ns\n", name,
              best_ns([&](int s) { return aba(model, data, qs[s], vs[s], as[s])[0]; }, calls));
  std::printf("%-8s crba                     %8.1f ns\n", name,
              best_ns([&](int s) { return crba(model, data, qs[s])(0, 0); }, calls));
  std::printf("%-8s computeABADerivatives    %8.1f ns\n", name, best_ns([&](int s) {
                computeABADerivatives(model, data, qs[s], vs[s], as[s]);
                return data.ddq_dq(0, 0);
              }, calls / 4));
}

int main(int argc, char** argv) {
  const int calls = argc > 1 ? std::atoi(argv[1]) : 400000;
  bench("scara", scara(), calls);
  bench("puma560", puma560(), calls);
  bench("arm7", arm7(), calls);
}
