#pragma once
// A 2D pose graph and its least-squares solution: nodes are poses, edges are measured relative
// poses between two nodes with their information (inverse covariance) matrices. optimize()
// moves the nodes to minimise the sum of squared, information-weighted edge errors by
// Gauss-Newton on the sparse normal equations (Grisetti, Kuemmerle, Stachniss and Burgard, "A
// Tutorial on Graph-Based SLAM", 2010, section IV), the first node held fixed (the gauge).
// Edges can carry a Huber kernel, so that a wrong loop closure pulls with a bounded force.

#include "agm/core/error.hpp"
#include "agm/sensor/pose2d.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace agm {

class PoseGraph {
 public:
  using Information = Eigen::Matrix3d;

  struct Edge {
    std::size_t from = 0;
    std::size_t to = 0;
    Pose2D measured;  // The pose of 'to' in the frame of 'from'.
    Information information = Information::Identity();
    double huber = 0.0;  // Huber kernel width on the whitened error; 0: plain least squares.
  };

  // Throws agm::Error for a pose that is not finite.
  std::size_t addNode(const Pose2D& pose) {
    if (!pose.isFinite()) throw Error("PoseGraph::addNode: a pose that is not finite");
    nodes_.push_back(pose);
    return nodes_.size() - 1;
  }
  // Throws agm::Error for an edge between nodes that do not exist, from a node to itself, or
  // with a measurement or information that is not finite.
  void addEdge(const Edge& edge) {
    if (edge.from >= nodes_.size() || edge.to >= nodes_.size() || edge.from == edge.to) {
      throw Error("PoseGraph::addEdge: an edge from node " + std::to_string(edge.from) + " to node " +
                  std::to_string(edge.to) + " of " + std::to_string(nodes_.size()) +
                  "; expected two different nodes that exist");
    }
    if (!edge.measured.isFinite() || !edge.information.allFinite() || !std::isfinite(edge.huber)) {
      throw Error("PoseGraph::addEdge: a measurement, information or kernel that is not finite");
    }
    edges_.push_back(edge);
  }
  // Removes the edges 'drop' says so of; returns how many.
  template <class Predicate>
  std::size_t removeEdgesIf(Predicate drop) {
    const std::size_t before = edges_.size();
    edges_.erase(std::remove_if(edges_.begin(), edges_.end(), drop), edges_.end());
    return before - edges_.size();
  }
  // The edge's error whitened by its information: sqrt(e^T Omega e).
  [[nodiscard]] double whitenedError(const Edge& edge) const { return whitened(edge, error(edge)); }

  [[nodiscard]] const std::vector<Pose2D>& nodes() const { return nodes_; }
  [[nodiscard]] const std::vector<Edge>& edges() const { return edges_; }

  // The edge's error: (measured^-1 * (from^-1 * to)) as (x, y, theta), theta in [-pi, pi).
  [[nodiscard]] Eigen::Vector3d error(const Edge& edge) const {
    const Pose2D& a = nodes_[edge.from];
    const Pose2D& b = nodes_[edge.to];
    Pose2D between = relativePose(a, b);
    between.theta = b.theta - a.theta;  // Wrapped once, with the measurement taken off, below.
    const Pose2D e = relativePose(edge.measured, between);
    return {e.x, e.y, e.theta};
  }

  // Sum over the edges of e^T Omega e (each through its kernel).
  [[nodiscard]] double cost() const {
    double total = 0.0;
    for (const Edge& edge : edges_) total += robustCost(edge, error(edge));
    return total;
  }

  // Gauss-Newton until a step moves no node by more than 'stop' (metres or radians) or
  // 'max_iterations' steps; returns the iterations run. Nodes 1.. move; node 0 stays. Every
  // node must be joined to node 0 by edges: where the system is singular (a node without
  // edges) nothing moves and 0 is returned.
  int optimize(int max_iterations = 20, double stop = 1e-6) {
    const std::size_t n = nodes_.size();
    if (n < 2 || edges_.empty()) return 0;
    const Eigen::Index size = static_cast<Eigen::Index>(3 * n);
    int iterations = 0;
    // The edges, so the matrix's pattern, stay the same through the iterations: its ordering and
    // symbolic factorisation are worked out once.
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    bool analyzed = false;
    for (; iterations < max_iterations; ++iterations) {
      std::vector<Eigen::Triplet<double>> triplets;
      triplets.reserve(edges_.size() * 36 + 3);
      Eigen::VectorXd b = Eigen::VectorXd::Zero(size);
      for (const Edge& edge : edges_) {
        const Eigen::Vector3d e = error(edge);
        Eigen::Matrix3d A, B;  // d e / d from, d e / d to.
        jacobians(edge, A, B);
        const Information omega = edge.information * kernelWeight(edge, e);
        const std::size_t blocks[2] = {edge.from, edge.to};
        const Eigen::Matrix3d* J[2] = {&A, &B};
        for (int p = 0; p < 2; ++p) {
          b.segment<3>(static_cast<Eigen::Index>(3 * blocks[p])) += J[p]->transpose() * omega * e;
          for (int q = 0; q < 2; ++q) {
            const Eigen::Matrix3d H = J[p]->transpose() * omega * *J[q];
            for (int r = 0; r < 3; ++r) {
              for (int c = 0; c < 3; ++c) {
                triplets.emplace_back(static_cast<int>(3 * blocks[p]) + r, static_cast<int>(3 * blocks[q]) + c, H(r, c));
              }
            }
          }
        }
      }
      for (int r = 0; r < 3; ++r) triplets.emplace_back(r, r, 1e12);  // Node 0 held fixed.
      Eigen::SparseMatrix<double> H(size, size);
      H.setFromTriplets(triplets.begin(), triplets.end());
      if (!analyzed) {
        solver.analyzePattern(H);
        analyzed = true;
      }
      solver.factorize(H);
      if (solver.info() != Eigen::Success) break;
      const Eigen::VectorXd step = solver.solve(-b);
      if (!step.allFinite()) break;
      for (std::size_t i = 0; i < n; ++i) {
        nodes_[i].x += step[static_cast<Eigen::Index>(3 * i)];
        nodes_[i].y += step[static_cast<Eigen::Index>(3 * i + 1)];
        nodes_[i].theta = Pose2D::normalizeAngle(nodes_[i].theta + step[static_cast<Eigen::Index>(3 * i + 2)]);
      }
      if (step.lpNorm<Eigen::Infinity>() < stop) {
        ++iterations;
        break;
      }
    }
    return iterations;
  }

 private:
  // The Jacobians of error(edge) with respect to the 'from' and 'to' poses (x, y, theta).
  void jacobians(const Edge& edge, Eigen::Matrix3d& A, Eigen::Matrix3d& B) const {
    const Pose2D& a = nodes_[edge.from];
    const Pose2D& b = nodes_[edge.to];
    const double c = std::cos(a.theta), s = std::sin(a.theta);
    const double cm = std::cos(edge.measured.theta), sm = std::sin(edge.measured.theta);
    Eigen::Matrix2d Rm_t;  // measured rotation, transposed
    Rm_t << cm, sm, -sm, cm;
    Eigen::Matrix2d Ra_t;  // from's rotation, transposed
    Ra_t << c, s, -s, c;
    Eigen::Matrix2d dRa_t;  // d(Ra^T)/d theta_a
    dRa_t << -s, c, -c, -s;
    const Eigen::Vector2d t(b.x - a.x, b.y - a.y);
    A.setZero();
    B.setZero();
    A.topLeftCorner<2, 2>() = -Rm_t * Ra_t;
    A.block<2, 1>(0, 2) = Rm_t * dRa_t * t;
    A(2, 2) = -1.0;
    B.topLeftCorner<2, 2>() = Rm_t * Ra_t;
    B(2, 2) = 1.0;
  }

  // |e|_Omega = sqrt(e^T Omega e) of an error 'e' of 'edge'.
  static double whitened(const Edge& edge, const Eigen::Vector3d& e) {
    return std::sqrt(std::max(0.0, e.dot(edge.information * e)));
  }
  // The Huber weight of an edge's error: 1 inside the kernel, k / |e|_Omega outside.
  static double kernelWeight(const Edge& edge, const Eigen::Vector3d& e) {
    if (edge.huber <= 0.0) return 1.0;
    const double norm = whitened(edge, e);
    return norm <= edge.huber ? 1.0 : edge.huber / norm;
  }
  static double robustCost(const Edge& edge, const Eigen::Vector3d& e) {
    const double norm = whitened(edge, e);
    if (edge.huber <= 0.0 || norm <= edge.huber) return norm * norm;
    return 2.0 * edge.huber * norm - edge.huber * edge.huber;
  }

  std::vector<Pose2D> nodes_;
  std::vector<Edge> edges_;
};

}  // namespace agm
