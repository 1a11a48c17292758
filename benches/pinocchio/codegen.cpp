// The C that `scara-cli codegen` writes, timed beside Pinocchio's C++ in one
// process, on the same robots and the same states: rnea against rnea,
// mass_matrix against crba, forward_dynamics against aba, rnea_derivatives
// against computeRNEADerivatives. Both sides are compiled by GCC at -O3 (the
// generated C by gcc, this file by g++; `./run codegen` does it all) and
// called as a user calls them: Pinocchio's templates inlined here, the
// generated functions across a translation unit, as linked from a library.
//
// Pinocchio reads the very URDF that scara's code was generated from (a TOML
// robot is written as URDF by `scara-cli convert`; ./run reads it with
// Pinocchio's parser in Python and writes the model joint by joint, as
// read_model takes it), and before anything is
// timed both must give the same results at every state: a model that differs
// stops the run instead of timing two different robots.
//
// States: 1024 in (-3, 3), drawn by std::mt19937_64, cycled through; the time
// is ns per call, the best of 9 rounds in which the two sides alternate, so
// that a machine shared with other work slows both alike.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

// The generated headers and SCARA_ROBOTS(X): X(name, label) for each robot,
// written by ./run codegen next to the code.
#include "robots.h"

using namespace pinocchio;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// The generated functions of one robot, as its header declares them.
struct Generated {
  void (*rnea)(const double*, const double*, const double*, double*);
  void (*mass_matrix)(const double*, double*);
  int (*forward_dynamics)(const double*, const double*, const double*, double*);
  void (*rnea_derivatives)(const double*, const double*, const double*, double*, double*);
};

struct Timing {
  double pinocchio = 1e30, generated = 1e30;
};

// Both sides' ns per call, `calls` calls cycling through the states, the two
// alternating round by round; the best round of each is kept.
template <class P, class G>
static Timing race(P&& pinocchio_call, G&& generated_call, int calls) {
  Timing t;
  double sink = 0;
  for (int round = 0; round < 9; ++round) {
    for (int side = 0; side < 2; ++side) {
      auto start = std::chrono::steady_clock::now();
      for (int k = 0; k < calls; ++k) sink += side == 0 ? pinocchio_call(k & 1023) : generated_call(k & 1023);
      double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / calls;
      double& best = side == 0 ? t.pinocchio : t.generated;
      best = std::min(best, ns);
    }
  }
  if (sink == 12345.678) std::printf("!");
  return t;
}

// The largest difference over an output relative to its largest entry (at
// least 1e-3), as the generator's own tests measure it.
static double relative_error(const double* generated, const double* reference, int n) {
  double difference = 0, scale = 1e-3;
  for (int i = 0; i < n; ++i) {
    difference = std::max(difference, std::abs(generated[i] - reference[i]));
    scale = std::max(scale, std::abs(reference[i]));
  }
  return difference / scale;
}

// Eigen's column-major matrix as the generated code's row-major array.
static std::vector<double> row_major(const MatrixXd& m) {
  std::vector<double> out(m.size());
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) out[i * m.cols() + j] = m(i, j);
  return out;
}

// The model ./run codegen wrote: per joint, its Pinocchio type (RZ,
// RevoluteUnaligned, …), parent, axis, placement (rotation row by row,
// translation) and inertia (mass, centre, rotational inertia at the centre).
static bool read_model(const std::string& path, Model& model) {
  std::ifstream in(path);
  std::string kind;
  while (in >> kind) {
    int parent;
    double x[28];
    in >> parent;
    for (double& v : x) in >> v;
    if (!in) return false;
    Eigen::Vector3d axis(x[0], x[1], x[2]);
    Eigen::Matrix3d rotation;
    rotation << x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10], x[11];
    const SE3 placement(rotation, Eigen::Vector3d(x[12], x[13], x[14]));
    Eigen::Matrix3d inertia;
    inertia << x[19], x[20], x[21], x[22], x[23], x[24], x[25], x[26], x[27];
    const Inertia body(x[15], Eigen::Vector3d(x[16], x[17], x[18]), inertia);
    JointModel joint;
    if (kind == "RX") joint = JointModelRX();
    else if (kind == "RY") joint = JointModelRY();
    else if (kind == "RZ") joint = JointModelRZ();
    else if (kind == "PX") joint = JointModelPX();
    else if (kind == "PY") joint = JointModelPY();
    else if (kind == "PZ") joint = JointModelPZ();
    else if (kind == "RevoluteUnaligned") joint = JointModelRevoluteUnaligned(axis);
    else if (kind == "PrismaticUnaligned") joint = JointModelPrismaticUnaligned(axis);
    else {
      std::fprintf(stderr, "%s: a %s joint, which scara does not model\n", path.c_str(), kind.c_str());
      return false;
    }
    const JointIndex id = model.addJoint(parent, joint, placement, "joint" + std::to_string(model.njoints));
    model.appendBodyToJoint(id, body);
  }
  return model.njoints > 1;
}

struct Measure {
  const char* function;
  const char* anchor;
  double goal;
};

static bool bench(const char* name, const char* label, const std::string& dir, const Generated& gen, int calls) {
  Model model;
  if (!read_model(dir + "/" + name + ".model", model)) {
    std::fprintf(stderr, "%s: no model read from %s.model\n", label, name);
    return false;
  }
  Data data(model);
  const int n = model.nv;
  if (model.nq != n) {
    std::fprintf(stderr, "%s: Pinocchio reads joints with nq != nv (continuous joints?), not comparable\n", name);
    return false;
  }
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<VectorXd> qs, vs, as;
  for (int k = 0; k < 1024; ++k) {
    qs.push_back(VectorXd::NullaryExpr(n, [&]() { return u(rng); }));
    vs.push_back(VectorXd::NullaryExpr(n, [&]() { return u(rng); }));
    as.push_back(VectorXd::NullaryExpr(n, [&]() { return u(rng); }));
  }
  std::vector<double> out(n), m(n * n), dq(n * n), dv(n * n);

  // The same results first, at every state.
  double worst[4] = {0, 0, 0, 0};
  for (int s = 0; s < 1024; ++s) {
    gen.rnea(qs[s].data(), vs[s].data(), as[s].data(), out.data());
    worst[0] = std::max(worst[0], relative_error(out.data(), rnea(model, data, qs[s], vs[s], as[s]).data(), n));
    gen.mass_matrix(qs[s].data(), m.data());
    crba(model, data, qs[s]);
    data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
    worst[1] = std::max(worst[1], relative_error(m.data(), row_major(data.M).data(), n * n));
    // Forward dynamics of the torques just computed: a state of well-scaled q̈.
    const VectorXd tau = rnea(model, data, qs[s], vs[s], as[s]);
    if (gen.forward_dynamics(qs[s].data(), vs[s].data(), tau.data(), out.data()) != 0) worst[2] = INFINITY;
    worst[2] = std::max(worst[2], relative_error(out.data(), aba(model, data, qs[s], vs[s], tau).data(), n));
    gen.rnea_derivatives(qs[s].data(), vs[s].data(), as[s].data(), dq.data(), dv.data());
    computeRNEADerivatives(model, data, qs[s], vs[s], as[s]);
    worst[3] = std::max(worst[3], std::max(relative_error(dq.data(), row_major(data.dtau_dq).data(), n * n),
                                           relative_error(dv.data(), row_major(data.dtau_dv).data(), n * n)));
  }

  if (*std::max_element(worst, worst + 4) > 1e-9) {
    std::fprintf(stderr,
                 "%s: the generated code and Pinocchio differ beyond 1e-9 (rnea %.1e, crba %.1e, aba %.1e, "
                 "derivatives %.1e): not the same robot, not timed\n",
                 label, worst[0], worst[1], worst[2], worst[3]);
    return false;
  }

  Timing t[4];
  t[0] = race([&](int s) { return rnea(model, data, qs[s], vs[s], as[s])[0]; },
              [&](int s) {
                gen.rnea(qs[s].data(), vs[s].data(), as[s].data(), out.data());
                return out[0];
              },
              calls);
  t[1] = race([&](int s) { return crba(model, data, qs[s])(0, 0); },
              [&](int s) {
                gen.mass_matrix(qs[s].data(), m.data());
                return m[0];
              },
              calls);
  t[2] = race([&](int s) { return aba(model, data, qs[s], vs[s], as[s])[0]; },
              [&](int s) {
                gen.forward_dynamics(qs[s].data(), vs[s].data(), as[s].data(), out.data());
                return out[0];
              },
              calls);
  t[3] = race(
      [&](int s) {
        computeRNEADerivatives(model, data, qs[s], vs[s], as[s]);
        return data.dtau_dq(0, 0);
      },
      [&](int s) {
        gen.rnea_derivatives(qs[s].data(), vs[s].data(), as[s].data(), dq.data(), dv.data());
        return dq[0];
      },
      calls / 4);

  const bool scara = std::string(name) == "scara";
  const Measure measures[4] = {{"rnea", "rnea", scara ? 0.10 : 0.15},
                               {"mass_matrix", "crba", 0.2},
                               {"forward_dynamics", "aba", 0.2},
                               {"rnea_derivatives", "computeRNEADerivatives", 0.25}};
  for (int f = 0; f < 4; ++f) {
    const double ratio = t[f].generated / t[f].pinocchio;
    std::printf("%-12s %3d  %-17s %-23s %9.1f %9.1f %7.3f  %5.2f %-4s %8.1e\n", label, n, measures[f].function,
                measures[f].anchor, t[f].pinocchio, t[f].generated, ratio, measures[f].goal,
                ratio <= measures[f].goal ? "met" : "", worst[f]);
  }
  return true;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: codegen DIR [CALLS]  (DIR: the generated code and URDFs of ./run codegen)\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int calls = argc > 2 ? std::atoi(argv[2]) : 200000;
  std::printf("%-12s %3s  %-17s %-23s %9s %9s %7s  %5s %-4s %8s\n", "robot", "dof", "generated C", "Pinocchio",
              "Pin. ns", "C ns", "ratio", "goal", "", "error");
  bool same = true;
#define SCARA_BENCH(name, label)                                                                    \
  same = bench(#name, label, dir,                                                                  \
               Generated{name##_rnea, name##_mass_matrix, name##_forward_dynamics, name##_rnea_derivatives}, \
               calls) &&                                                                           \
         same;
  SCARA_ROBOTS(SCARA_BENCH)
  return same ? 0 : 1;
}
