#include "algorithms/blocks/mapping/pose_graph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

namespace rgbd::blocks {

Information information_from_points(const std::vector<Eigen::Vector3d>& pts) {
  Information I = Information::Zero();
  for (const auto& p : pts) {
    Eigen::Matrix<double, 3, 6> G;
    G << 0, p.z(), -p.y(), 1, 0, 0, -p.z(), 0, p.x(), 0, 1, 0, p.y(), -p.x(), 0, 0, 0, 1;
    I += G.transpose() * G;
  }
  return I;
}

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Criteria = PoseGraphOptimiser::Criteria;

/// An edge as the solver sees it: the inverse of its measurement, and the line process l_ij of Choi, Zhou
/// & Koltun (CVPR 2015) eq. (2) in `confidence` (1 and fixed for an odometry edge).
struct SolverEdge {
  size_t source, target;
  Eigen::Matrix4d measured_inverse;
  Information information;
  bool uncertain;
  double confidence = 1.0;
};

struct Graph {
  std::vector<Eigen::Matrix4d> poses;
  std::vector<SolverEdge> edges;
};

/// The 6-vector (omega_x, omega_y, omega_z, t) of a transform near the identity, with sin x ~ x and
/// cos x ~ 1 (Choi et al. 2015, the linearised SE(3) of their eq. (6)).
Vector6 small_motion(const Eigen::Matrix4d& m) {
  Vector6 v;
  v << (m(2, 1) - m(1, 2)) / 2.0, (m(0, 2) - m(2, 0)) / 2.0, (m(1, 0) - m(0, 1)) / 2.0, m(0, 3), m(1, 3), m(2, 3);
  return v;
}

/// The generator of the small motion's k-th coordinate (rotation about x, y, z, then translation along x, y, z).
Eigen::Matrix4d generator(int k) {
  Eigen::Matrix4d g = Eigen::Matrix4d::Zero();
  switch (k) {
    case 0:
      g(1, 2) = -1;
      g(2, 1) = 1;
      break;
    case 1:
      g(0, 2) = 1;
      g(2, 0) = -1;
      break;
    case 2:
      g(0, 1) = -1;
      g(1, 0) = 1;
      break;
    default:
      g(k - 3, 3) = 1;
  }
  return g;
}

/// A pose update: rotation Rz(v2) Ry(v1) Rx(v0) and translation v3..5, applied on the left.
Eigen::Matrix4d update_matrix(const Vector6& v) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) =
      (Eigen::AngleAxisd(v(2), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(v(1), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(v(0), Eigen::Vector3d::UnitX()))
          .matrix();
  m.block<3, 1>(0, 3) = v.tail<3>();
  return m;
}

/// Euler angles (x, y, z) and translation of a pose: the scale the relative-increment test compares a step to.
Vector6 pose_vector(const Eigen::Matrix4d& p) {
  Vector6 v;
  const Eigen::Matrix3d R = p.block<3, 3>(0, 0);
  const double sy = std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0));
  const bool singular = sy < 1e-6;
  v(0) = singular ? std::atan2(-R(1, 2), R(1, 1)) : std::atan2(R(2, 1), R(2, 2));
  v(1) = std::atan2(-R(2, 0), sy);
  v(2) = singular ? 0.0 : std::atan2(R(1, 0), R(0, 0));
  v.tail<3>() = p.block<3, 1>(0, 3);
  return v;
}

Eigen::VectorXd all_pose_vectors(const Graph& g) {
  Eigen::VectorXd x(6 * g.poses.size());
  for (size_t i = 0; i < g.poses.size(); ++i) x.segment<6>(6 * i) = pose_vector(g.poses[i]);
  return x;
}

/// Each edge's misalignment e_ij = small_motion(X_ij^-1 T_target^-1 T_source) (Choi et al. 2015 eq. (6)).
std::vector<Vector6> misalignments(const Graph& g) {
  std::vector<Vector6> zeta(g.edges.size());
  for (size_t k = 0; k < g.edges.size(); ++k) {
    const SolverEdge& e = g.edges[k];
    zeta[k] = small_motion(e.measured_inverse * g.poses[e.target].inverse() * g.poses[e.source]);
  }
  return zeta;
}

/// The objective of Choi et al. 2015 eq. (3): sum of l e^T Lambda e + mu (sqrt(l) - 1)^2.
double objective(const Graph& g, const std::vector<Vector6>& zeta, double mu) {
  double sum = 0.0;
  for (size_t k = 0; k < g.edges.size(); ++k) {
    const double l = g.edges[k].confidence;
    sum += l * zeta[k].transpose() * g.edges[k].information * zeta[k] + mu * std::pow(std::sqrt(l) - 1, 2.0);
  }
  return sum;
}

/// The closed-form line process dE/dl = 0: l = (mu / (mu + e^T Lambda e))^2, on the uncertain edges.
void update_line_processes(Graph& g, const std::vector<Vector6>& zeta, double mu) {
  for (size_t k = 0; k < g.edges.size(); ++k) {
    SolverEdge& e = g.edges[k];
    if (!e.uncertain) continue;
    const double r2 = zeta[k].transpose() * e.information * zeta[k];
    const double w = mu / (mu + r2);
    e.confidence = w * w;
  }
}

/// mu = preference * distance^2 * mean correspondence count (Choi et al. 2015 sec. 5; the count is the
/// information's translation entry, information_from_points' N).
double line_process_weight(const Graph& g, const PoseGraphOptimiser::Setting& s) {
  if (g.edges.empty()) return 0.0;
  double mean = 0.0;
  for (const auto& e : g.edges) mean += e.information(5, 5);
  mean /= double(g.edges.size());
  return s.preference_loop_closure * std::pow(s.max_correspondence_distance, 2) * mean;
}

/// The Gauss-Newton system H delta = b of the weighted misalignments, one 6x6 block per node pair that an
/// edge joins: sparse, so its size and its factorisation grow with the edges, not with the nodes squared.
struct LinearSystem {
  Eigen::SparseMatrix<double> H;
  Eigen::VectorXd b;
  double max_diagonal = 0.0;
};

LinearSystem linear_system(const Graph& g, const std::vector<Vector6>& zeta) {
  const size_t n = 6 * g.poses.size();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(g.edges.size() * 4 * 36);
  LinearSystem sys;
  sys.b = Eigen::VectorXd::Zero(long(n));
  auto add_block = [&](size_t row, size_t col, const Matrix6& m) {
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < 6; ++r) triplets.emplace_back(int(row + r), int(col + c), m(r, c));
  };
  for (size_t k = 0; k < g.edges.size(); ++k) {
    const SolverEdge& e = g.edges[k];
    const Eigen::Matrix4d left = e.measured_inverse * g.poses[e.target].inverse();
    const Eigen::Matrix4d& right = g.poses[e.source];
    Matrix6 Js, Jt;  // d e / d (update of the source), d e / d (update of the target)
    for (int i = 0; i < 6; ++i) {
      const Eigen::Matrix4d G = generator(i);
      Js.col(i) = small_motion(left * G * right);
      Jt.col(i) = small_motion(left * -G * right);
    }
    const Matrix6 JsT_info = Js.transpose() * e.information, JtT_info = Jt.transpose() * e.information;
    const Vector6 eT_info = zeta[k].transpose() * e.information;
    const double l = e.confidence;
    const size_t s = 6 * e.source, t = 6 * e.target;
    add_block(s, s, l * JsT_info * Js);
    add_block(s, t, l * JsT_info * Jt);
    add_block(t, s, l * JtT_info * Js);
    add_block(t, t, l * JtT_info * Jt);
    sys.b.segment<6>(long(s)) -= (l * eT_info.transpose() * Js).transpose();
    sys.b.segment<6>(long(t)) -= (l * eT_info.transpose() * Jt).transpose();
  }
  sys.H.resize(long(n), long(n));
  sys.H.setFromTriplets(triplets.begin(), triplets.end());
  sys.H.prune(0.0);  // entries that sum to exactly zero leave the pattern
  for (long i = 0; i < long(n); ++i) sys.max_diagonal = std::max(sys.max_diagonal, sys.H.coeff(i, i));
  return sys;
}

/// (H + lambda I) delta = b by sparse Cholesky (LDL^T with a fill-reducing ordering).
Eigen::VectorXd solve_damped(const LinearSystem& sys, double lambda) {
  Eigen::SparseMatrix<double> damped = sys.H;
  for (long i = 0; i < damped.rows(); ++i) damped.coeffRef(i, i) += lambda;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(damped);
  if (ldlt.info() == Eigen::Success) {
    Eigen::VectorXd x = ldlt.solve(sys.b);
    if (ldlt.info() == Eigen::Success) return x;
  }
  return Eigen::MatrixXd(damped).ldlt().solve(sys.b);  // an indefinite system: the dense fallback
}

Graph moved(const Graph& g, const Eigen::VectorXd& delta) {
  Graph out = g;
  for (size_t i = 0; i < out.poses.size(); ++i)
    out.poses[i] = update_matrix(delta.segment<6>(6 * long(i))) * out.poses[i];
  return out;
}

/// Levenberg-Marquardt over the poses with the line processes updated after every accepted step (Choi et
/// al. 2015 sec. 4; the damping schedule of Nielsen's rule, lambda scaled by max(1/3, min(2/3, 1 - (2 rho - 1)^3))).
void levenberg_marquardt(Graph& g, const PoseGraphOptimiser::Setting& s, const Criteria& c) {
  const double mu = line_process_weight(g, s);
  std::vector<Vector6> zeta = misalignments(g);
  double residual = objective(g, zeta, mu);
  update_line_processes(g, zeta, mu);
  Eigen::VectorXd x = all_pose_vectors(g);
  LinearSystem sys = linear_system(g, zeta);
  double lambda = 1e-5 * sys.max_diagonal, nu = 2.0, rho = 0.0;
  bool stop = sys.b.maxCoeff() < c.min_right_term;
  for (int iteration = 0; !stop; ++iteration) {
    int tries = 0;
    do {
      const Eigen::VectorXd delta = solve_damped(sys, lambda);
      stop = delta.norm() < c.min_relative_increment * (x.norm() + c.min_relative_increment);
      if (!stop) {
        Graph candidate = moved(g, delta);
        const std::vector<Vector6> zeta_new = misalignments(candidate);
        const double residual_new = objective(g, zeta_new, mu);
        rho = (residual - residual_new) / (delta.dot(lambda * delta + sys.b) + 1e-3);
        if (rho > 0) {
          if (residual - residual_new < c.min_relative_residual_increment * residual) {
            stop = true;
            break;
          }
          lambda *= std::max(c.lower_scale_factor, std::min(1.0 - std::pow(2 * rho - 1, 3), c.upper_scale_factor));
          nu = 2.0;
          residual = residual_new;
          zeta = zeta_new;
          g = std::move(candidate);
          x = all_pose_vectors(g);
          update_line_processes(g, zeta, mu);
          sys = linear_system(g, zeta);
          if (sys.b.maxCoeff() < c.min_right_term) {
            stop = true;
            break;
          }
        } else {
          lambda *= nu;
          nu *= 2;
        }
      }
      stop = stop || ++tries >= c.max_lm_tries;
    } while (!(rho > 0 || stop));
    stop = stop || residual < c.min_residual || iteration >= c.max_iterations;
  }
}

/// The closures whose line process fell to the prune threshold or below leave the graph.
Graph without_pruned_closures(const Graph& g, double threshold) {
  Graph out{g.poses, {}};
  for (const auto& e : g.edges)
    if (!e.uncertain || e.confidence > threshold) out.edges.push_back(e);
  return out;
}

bool connected(size_t nodes, const std::vector<PoseGraphEdge>& edges) {
  std::vector<size_t> parent(nodes);
  std::iota(parent.begin(), parent.end(), size_t(0));
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  size_t components = nodes;
  for (const auto& e : edges)
    if (const size_t a = root(e.source), b = root(e.target); a != b) {
      parent[a] = b;
      --components;
    }
  return components <= 1;
}

}  // namespace

PoseGraphOptimiser::Result PoseGraphOptimiser::optimise(const std::vector<Pose>& initial,
                                                        const std::vector<PoseGraphEdge>& edges) const {
  Graph g;
  for (const Pose& p : initial) g.poses.push_back(p.matrix());
  for (const auto& e : edges) {
    if (e.source >= initial.size() || e.target >= initial.size())
      throw std::invalid_argument("pose graph: edge to a node that does not exist");
    g.edges.push_back({e.source, e.target, e.T_target_source.matrix().inverse(), e.information, e.loop_closure});
  }
  Result r;
  if (connected(initial.size(), edges)) {
    // Optimise, drop the closures the line processes reject, optimise again and drop again (the pruning of
    // Choi et al. 2015 sec. 4), then hold node 0 where it started.
    levenberg_marquardt(g, setting, criteria);
    g = without_pruned_closures(g, setting.edge_prune_threshold);
    levenberg_marquardt(g, setting, criteria);
    g = without_pruned_closures(g, setting.edge_prune_threshold);
    const Eigen::Matrix4d hold = initial.front().matrix() * g.poses.front().inverse();
    for (auto& p : g.poses) p = hold * p;
  }  // else: a graph in pieces is left as it came (nothing ties the pieces' frames together)
  for (const auto& m : g.poses) {
    Pose p;
    p.matrix() = m;
    r.poses.push_back(p);
  }
  for (const auto& e : g.edges) r.loop_closures_kept += e.uncertain;
  return r;
}

}  // namespace rgbd::blocks
