// mirror_prediction.hpp -- the 3-RSR family's cold-start prediction, for the native engine.
//
// The same maths as rsrkit.rsr.stack.Stack.predict on rsrkit.rsr.closed_form (the paper's
// eqs. 9-17 with the errata fixed, docs/mechanisms.md): each layer in its designed
// (mirror) mode, the knees C_i = (R - l cos beta_i) u_i + l sin beta_i z, the knee plane's
// normal n (n_z > 0), the platform at 2 (n . C_1) n rotated by (I - 2 n n^T) diag(1, 1, -1),
// the layers composed (coupled: every layer with the first layer's inputs), and the
// configuration that puts each platform's floating joint there, every platform-side
// revolute at minus its input. A degenerate knee triangle gives no prediction (the
// engine then predicts along the start's tangent, as Python does when predict() is None).
// The engine sees it through its generic Predictor interface (fk_engine.hpp).
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "fk_engine.hpp"

namespace rsrkit_native {

struct MirrorLayer {
  std::array<Index, 3> input_q, passive_q;
  int joint = 0, parent = 0;     // the platform's floating joint and its parent joint
  Index idx_q = 0;               // the floating joint's 7 coordinates start here
  SE3 frame_inverse;             // inverse of the platform frame's placement in the joint
  SE3 joint_placement;           // model.jointPlacements[joint]
};

class MirrorStackPrediction : public Predictor {
 public:
  double R = 0.0, l = 0.0, triangle_tolerance = 1e-6;
  bool coupled = true;
  Eigen::Matrix3d U = Eigen::Matrix3d::Zero();  // radial unit vectors u_i as rows
  std::vector<MirrorLayer> layers;

  // One layer's pose relative to its base for inputs beta; false when degenerate.
  bool layer_pose(const double *beta, SE3 &pose) const {
    Eigen::Matrix3d knees;  // rows C_i
    for (int i = 0; i < 3; ++i) {
      const double rho = R - l * std::cos(beta[i]);
      knees.row(i) = rho * U.row(i);
      knees(i, 2) = l * std::sin(beta[i]);
    }
    const Eigen::Vector3d c1 = knees.row(0).transpose();
    const Eigen::Vector3d e12 = knees.row(1).transpose() - c1;
    const Eigen::Vector3d e13 = knees.row(2).transpose() - c1;
    const Eigen::Vector3d e23 = knees.row(2).transpose() - knees.row(1).transpose();
    Eigen::Vector3d normal = e12.cross(e13);
    const double longest_sq =
        std::max(std::max(e12.squaredNorm(), e13.squaredNorm()), e23.squaredNorm());
    const double tol = triangle_tolerance * l;
    if (normal.squaredNorm() <= tol * tol * longest_sq) return false;
    if (normal[2] < 0.0) normal = -normal;
    const double horizontal = std::hypot(normal[0], normal[1]);
    const Eigen::Vector3d n =
        normal / std::sqrt(horizontal * horizontal + normal[2] * normal[2]);
    const double d = n.dot(c1);
    Eigen::Matrix3d rot = -2.0 * n * n.transpose();
    rot.diagonal().array() += 1.0;
    rot.col(2) *= -1.0;
    pose = SE3(rot, 2.0 * d * n);
    return true;
  }

  bool predict(const Eigen::VectorXd &motors, Eigen::VectorXd &q) const override {
    const size_t n = layers.size();
    std::vector<SE3> relative(n);
    for (size_t k = 0; k < n; ++k) {
      const double *beta = motors.data() + (coupled ? 0 : 3 * k);
      if (coupled && k > 0)
        relative[k] = relative[0];
      else if (!layer_pose(beta, relative[k]))
        return false;
    }
    std::vector<std::pair<int, SE3>> world{{0, SE3::Identity()}};
    SE3 platform = SE3::Identity();
    for (size_t k = 0; k < n; ++k) {
      const MirrorLayer &layer = layers[k];
      const double *beta = motors.data() + (coupled ? 0 : 3 * k);
      for (int i = 0; i < 3; ++i) {
        q[layer.input_q[i]] = beta[i];
        q[layer.passive_q[i]] = -beta[i];
      }
      platform = k == 0 ? relative[0] : SE3(platform * relative[k]);
      const SE3 joint_world = platform * layer.frame_inverse;
      const SE3 *parent = nullptr;
      for (const auto &entry : world)
        if (entry.first == layer.parent) parent = &entry.second;
      if (parent == nullptr) return false;
      const SE3 local = (*parent * layer.joint_placement).actInv(joint_world);
      q.segment<3>(layer.idx_q) = local.translation();
      const Eigen::Quaterniond quat(local.rotation());
      q.segment<4>(layer.idx_q + 3) = quat.coeffs();
      world.emplace_back(layer.joint, joint_world);
    }
    return true;
  }
};

}  // namespace rsrkit_native
