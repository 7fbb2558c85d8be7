// stack_kernels.hpp -- the 3-RSR family's batch kernels: closed form, workspace labels,
// design measurements, one sample at a time in C++.
//
// Each function is a line-by-line port of the numpy reference named in its comment
// (rsrkit.rsr.closed_form, .closed_form_jacobian, .workspace, .collisions,
// .design.evaluate), with the same formulas, thresholds and order of tests, so that the
// two give the same labels and the same numbers up to rounding; tests/test_rsr_kernels.py
// checks that on seeded sweeps. The numpy code stays the reference and the fallback.
// The layout (radial and tangent unit vectors), the thresholds and the collision pair
// tables come from Python (rsrkit.rsr.native), so that they are written once.
//
// Frames: world = base frame (z up); a layer's pose is its platform frame in the frame
// of the platform below. Units: m, rad.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "predictor.hpp"  // rsrkit/core/solve/native: how the engine calls a prediction

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace rsrkit_rsr {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double kTiny = 1e-300;  // collisions._TINY
constexpr std::int8_t kClosed = 0, kSingular = 1, kCrossing = 2, kColliding = 3;

struct Pose {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
};

inline Pose compose(const Pose &a, const Pose &b) { return {a.p + a.R * b.p, a.R * b.R}; }

// One mirror layer (closed_form._layer_pose).
struct LayerState {
  std::array<Vec3, 3> knees;
  Vec3 mkp;      // C1C2 x C1C3, flipped to p > 0
  Vec3 normal;   // its unit vector
  double d = 0;  // n . C1
  Pose pose;     // platform O1 = 2 d n, Rot = (I - 2 n n^T) diag(1, 1, -1)
  bool degenerate = false;  // knee triangle below the closed form's tolerance
};

struct Layout {
  std::array<Vec3, 3> U, T;  // radial u_i and tangent t_i unit vectors
};

inline void knee_points(const double *beta, double R, double l, const Layout &lay,
                        std::array<Vec3, 3> &knees) {
  for (int i = 0; i < 3; ++i) {
    const double rho = R - l * std::cos(beta[i]);
    knees[i] = Vec3(rho * lay.U[i].x(), rho * lay.U[i].y(), l * std::sin(beta[i]));
  }
}

inline Mat3 mirror_rotation(const Vec3 &n) {
  const double nx = n.x(), ny = n.y(), nz = n.z();
  const double xy = -2.0 * nx * ny, xz = -2.0 * nx * nz, yz = -2.0 * ny * nz;
  Mat3 rot;
  rot << 1.0 - 2.0 * nx * nx, xy, -xz, xy, 1.0 - 2.0 * ny * ny, -yz, xz, yz,
      2.0 * nz * nz - 1.0;
  return rot;
}

// closed_form._layer_pose from the knees already in ``out``; `triangle_tolerance` is
// KNEE_TRIANGLE_TOLERANCE (times l here).
inline void mirror_layer(double l, double triangle_tolerance, LayerState &out) {
  const Vec3 &c1 = out.knees[0];
  const Vec3 a = out.knees[1] - c1, b = out.knees[2] - c1, c = b - a;
  Vec3 mkp(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
           a.x() * b.y() - a.y() * b.x());
  const double area_sq = mkp.squaredNorm();
  const double longest_sq = std::max(std::max(a.squaredNorm(), b.squaredNorm()), c.squaredNorm());
  const double tol = triangle_tolerance * l;
  out.degenerate = area_sq <= tol * tol * longest_sq;
  if (mkp.z() < 0.0) mkp = -mkp;
  out.mkp = mkp;
  out.normal = mkp * (1.0 / std::sqrt(area_sq));
  out.d = out.normal.dot(c1);
  out.pose.p = (2.0 * out.d) * out.normal;
  out.pose.R = mirror_rotation(out.normal);
}

// closed_form._layer_pose: the knees, then the mirror layer.
inline void layer_state(const double *beta, double R, double l, double triangle_tolerance,
                        const Layout &lay, LayerState &out) {
  knee_points(beta, R, l, lay, out.knees);
  mirror_layer(l, triangle_tolerance, out);
}

// workspace.knee_triangle_height: |C1C2 x C1C3| / longest side [m].
inline double knee_triangle_height(const std::array<Vec3, 3> &k) {
  const Vec3 e12 = k[1] - k[0], e13 = k[2] - k[0], e23 = k[2] - k[1];
  const double longest =
      std::sqrt(std::max(std::max(e12.squaredNorm(), e13.squaredNorm()), e23.squaredNorm()));
  const double area2 = e12.cross(e13).norm();
  return longest > 0.0 ? area2 / longest : 0.0;
}

// workspace._leg_condition: sigma_min / sigma_max of the leg equations' Jacobian.
inline double leg_condition(const Pose &layer, const std::array<Vec3, 3> &knees, double R,
                            double l, const Layout &lay) {
  Mat6 J;
  for (int i = 0; i < 3; ++i) {
    const Vec3 r = R * (layer.R * lay.U[i]);
    const Vec3 w = layer.R * lay.T[i];
    const Vec3 d = layer.p + r - knees[i];
    J.block<1, 3>(2 * i, 0) = (d / l).transpose();
    J.block<1, 3>(2 * i, 3) = (r.cross(d) / (l * l)).transpose();
    J.block<1, 3>(2 * i + 1, 0) = w.transpose();
    J.block<1, 3>(2 * i + 1, 3) = ((r.cross(w) + w.cross(d)) / l).transpose();
  }
  const Mat6 JtJ = J.transpose() * J;
  Eigen::SelfAdjointEigenSolver<Mat6> solver(JtJ, Eigen::EigenvaluesOnly);
  const auto &w = solver.eigenvalues();  // ascending
  const double top = w(5);
  const double ratio = top > 0.0 ? std::max(w(0), 0.0) / top : 0.0;
  return std::sqrt(ratio);
}

// ---------------------------------------------------------------- collisions (collisions.py)
struct Part {
  int kind = 0;  // 0 lower, 1 knee, 2 upper (collisions.KINDS)
  int layer = 1;  // 1-based
  int leg = 0;
  double radius = 0.0, half = 0.0;
};

struct CollisionModel {
  std::vector<Part> parts;
  std::vector<std::array<int, 2>> caps;   // capsule pairs
  std::vector<std::array<int, 2>> discs;  // (part, disc) pairs, disc 0 = base
  std::vector<int> ground;                // parts tested against the mounting surface
};

inline double disc_extent(const Vec3 &nrm, const Vec3 &axis, double R, double h) {
  const double cos = std::abs(nrm.dot(axis));
  return R * std::sqrt(std::clamp(1.0 - cos * cos, 0.0, 1.0)) + h * cos;
}

inline bool discs_meet(const Vec3 &ca, const Vec3 &na, const Vec3 &cb, const Vec3 &nb,
                       double R, double h) {
  const Vec3 cross = na.cross(nb), centre = cb - ca;
  const Vec3 *axes[4] = {&na, &nb, &cross, &centre};
  for (const Vec3 *axis : axes) {
    const double norm = axis->norm();
    if (!(norm > 1e-9)) continue;
    const Vec3 unit = *axis / norm;
    const double gap = std::abs(centre.dot(unit)) - disc_extent(na, unit, R, h) -
                       disc_extent(nb, unit, R, h);
    if (gap > 0.0) return false;
  }
  return true;
}

inline double clip01(double x) { return std::clamp(x, 0.0, 1.0); }

inline double segment_distance(const Vec3 &p0, const Vec3 &p1, const Vec3 &q0, const Vec3 &q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r);
  const double b = d1.dot(d2), c = d1.dot(r);
  const double denom = a * e - b * b;
  double s = denom > 1e-12 * a * e ? clip01((b * f - c * e) / std::max(denom, kTiny)) : 0.0;
  double t = (b * s + f) / std::max(e, kTiny);
  if (t < 0.0) {
    s = clip01(-c / std::max(a, kTiny));
  } else if (t > 1.0) {
    s = clip01((b - c) / std::max(a, kTiny));
  }
  t = clip01(t);
  return (r + s * d1 - t * d2).norm();
}

inline bool capsule_meets_disc(const Vec3 &p0, const Vec3 &p1, double r, const Vec3 &c,
                               const Vec3 &nrm, double R, double h) {
  const double u0 = (p0 - c).dot(nrm), u1 = (p1 - c).dot(nrm);
  const double lo = -h - r, hi = h + r, du = u1 - u0;
  double t0 = 0.0, t1 = 1.0;
  bool overlap;
  if (std::abs(du) > kTiny) {
    const double ta = (lo - u0) / du, tb = (hi - u0) / du;
    t0 = std::max(std::min(ta, tb), 0.0);
    t1 = std::min(std::max(ta, tb), 1.0);
    overlap = t0 <= t1;
  } else {
    overlap = (u0 >= lo) && (u0 <= hi);
  }
  const Vec3 d = p1 - p0;
  Vec3 a = p0 + t0 * d - c, b = p0 + t1 * d - c;
  a -= a.dot(nrm) * nrm;
  b -= b.dot(nrm) * nrm;
  const Vec3 ab = b - a;
  const double s = clip01(-a.dot(ab) / std::max(ab.dot(ab), kTiny));
  const Vec3 closest = a + s * ab;
  return overlap && (closest.norm() <= R + r);
}

// collisions.colliding for one sample: frames[0] is the base, frames[k] platform k.
inline bool colliding(const std::vector<Pose> &frames, const std::array<Vec3, 3> &knees,
                      const CollisionModel &cm, double R, double h, const Layout &lay,
                      std::vector<Vec3> &start, std::vector<Vec3> &end,
                      std::vector<Vec3> &middle) {
  const int layers = static_cast<int>(frames.size()) - 1;
  const std::size_t np = cm.parts.size();
  start.resize(np);
  end.resize(np);
  middle.resize(np);
  for (std::size_t q = 0; q < np; ++q) {
    const Part &part = cm.parts[q];
    const Pose &below = frames[part.layer - 1];
    const Vec3 c = below.p + below.R * knees[part.leg];
    if (part.kind == 0) {
      start[q] = below.p + below.R * (R * lay.U[part.leg]);
      end[q] = c;
    } else if (part.kind == 2) {
      const Pose &above = frames[part.layer];
      start[q] = c;
      end[q] = above.p + above.R * (R * lay.U[part.leg]);
    } else {
      start[q] = c;
      end[q] = c;
    }
    middle[q] = 0.5 * (start[q] + end[q]);
  }
  for (int g : cm.ground) {
    if (std::min(start[g].z(), end[g].z()) - cm.parts[g].radius < -h) return true;
  }
  const Vec3 up(0.0, 0.0, 1.0);
  for (int k = 1; k <= layers; ++k) {
    if (frames[k].p.z() - disc_extent(frames[k].R.col(2), up, R, h) < -h) return true;
  }
  for (int a = 0; a <= layers; ++a) {
    for (int b = a + 1; b <= layers; ++b) {
      if (discs_meet(frames[a].p, frames[a].R.col(2), frames[b].p, frames[b].R.col(2), R, h))
        return true;
    }
  }
  const double disc_reach = std::hypot(R, h);
  for (const auto &pd : cm.discs) {
    const Part &part = cm.parts[pd[0]];
    const Vec3 &c = frames[pd[1]].p;
    const Vec3 nrm = frames[pd[1]].R.col(2);
    const double u0 = (start[pd[0]] - c).dot(nrm), u1 = (end[pd[0]] - c).dot(nrm);
    const double slab = h + part.radius;
    if ((u0 > slab && u1 > slab) || (u0 < -slab && u1 < -slab)) continue;
    const double bound = part.half + part.radius + disc_reach;
    if ((middle[pd[0]] - c).squaredNorm() > bound * bound) continue;
    if (capsule_meets_disc(start[pd[0]], end[pd[0]], part.radius, c, nrm, R, h)) return true;
  }
  for (const auto &ab : cm.caps) {
    const Part &pa = cm.parts[ab[0]], &pb = cm.parts[ab[1]];
    const double bound = pa.half + pa.radius + pb.half + pb.radius;
    if ((middle[ab[0]] - middle[ab[1]]).squaredNorm() > bound * bound) continue;
    if (segment_distance(start[ab[0]], end[ab[0]], start[ab[1]], end[ab[1]]) <
        pa.radius + pb.radius)
      return true;
  }
  return false;
}

// ---------------------------------------------------------------- a coupled stack
struct Thresholds {
  double triangle = 1e-6;      // closed_form.KNEE_TRIANGLE_TOLERANCE
  double knee_height = 2e-6;   // workspace.KNEE_HEIGHT_TOLERANCE
  double condition = 1e-3;     // workspace.CONDITION_TOLERANCE
};

struct Sample {  // one classified sample (workspace.classify)
  std::int8_t label = kSingular;
  double knee_height = 0.0, condition = 0.0;
  bool posed = false;  // top pose computed (the knee triangle is not degenerate)
  Pose top;
};

// Working memory of one call (one thread).
struct Scratch {
  LayerState layer;
  std::vector<Pose> frames;
  std::vector<Vec3> start, end, middle;
};

// A coupled stack of identical mirror layers (read-only: calls may run in parallel).
struct CoupledStack {
  double R = 0, l = 0, h = 0;  // h: half the plate thickness
  int layers = 1;
  Layout lay;
  Thresholds th;
  CollisionModel cm;

  // workspace.classify for one input vector. closed_only (workspace.closed_samples):
  // only "closed or not" is asked, so the cheap tests run first and the conditioning
  // (a 6 x 6 eigenvalue problem) last; the labels of other samples may then differ.
  Sample classify(const double *beta, Scratch &w, bool closed_only = false) const {
    knee_points(beta, R, l, lay, w.layer.knees);
    const double height = knee_triangle_height(w.layer.knees) / l;
    if (height < th.knee_height) {  // singular, condition 0, no pose
      Sample s;
      s.knee_height = height;
      return s;
    }
    mirror_layer(l, th.triangle, w.layer);
    return classify_posed(beta, height, w, closed_only);
  }

  // The rest of classify, once w.layer holds the sample's (non-degenerate) layer.
  Sample classify_posed(const double *beta, double knee_height, Scratch &w,
                        bool closed_only) const {
    Sample s;
    s.knee_height = knee_height;
    const LayerState &layer = w.layer;
    std::vector<Pose> &frames = w.frames;
    frames.resize(layers + 1);
    frames[0] = Pose();
    frames[1] = layer.pose;
    for (int k = 2; k <= layers; ++k) frames[k] = compose(frames[k - 1], layer.pose);
    s.posed = true;
    s.top = frames[layers];
    bool crossing = false;
    for (int i = 0; i < 3; ++i) crossing |= (R - l * std::cos(beta[i]) < 0.0);
    if (closed_only) {
      if (crossing) {
        s.label = kCrossing;
      } else if (colliding(frames, layer.knees, cm, R, h, lay, w.start, w.end, w.middle)) {
        s.label = kColliding;
      } else {
        s.condition = leg_condition(layer.pose, layer.knees, R, l, lay);
        s.label = s.condition < th.condition ? kSingular : kClosed;
      }
      return s;
    }
    s.condition = leg_condition(layer.pose, layer.knees, R, l, lay);
    if (s.condition < th.condition) {
      s.label = kSingular;
    } else if (crossing) {
      s.label = kCrossing;
    } else if (colliding(frames, layer.knees, cm, R, h, lay, w.start, w.end, w.middle)) {
      s.label = kColliding;
    } else {
      s.label = kClosed;
    }
    return s;
  }
};

// closed_form_jacobian.rotation_vectors for one rotation.
inline Vec3 rotation_vector(const Mat3 &rot) {
  const Vec3 axis = 0.5 * Vec3(rot(2, 1) - rot(1, 2), rot(0, 2) - rot(2, 0), rot(1, 0) - rot(0, 1));
  const double sin = axis.norm();
  const double cos = 0.5 * (rot.trace() - 1.0);
  const double angle = std::atan2(sin, cos);
  return axis * (sin > 1e-12 ? angle / sin : 1.0);
}

inline Mat3 skew(const Vec3 &v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

struct StackJacobian {
  Pose top;
  Mat3 linear, angular;  // column j per input j
};

// closed_form_jacobian.stack_jacobian for one sample (the layer state is computed).
inline StackJacobian stack_jacobian(const double *beta, const LayerState &layer, double l,
                                    int layers, const Layout &lay) {
  const auto &k = layer.knees;
  const Vec3 &n = layer.normal;
  const double area = layer.mkp.norm();
  const Vec3 e12 = k[1] - k[0], e13 = k[2] - k[0];
  const double sign = (e12.x() * e13.y() - e12.y() * e13.x() < 0.0) ? -1.0 : 1.0;
  std::array<Vec3, 3> dknee;
  for (int i = 0; i < 3; ++i) {
    const double sb = std::sin(beta[i]);
    dknee[i] = Vec3(l * sb * lay.U[i].x(), l * sb * lay.U[i].y(), l * std::cos(beta[i]));
  }
  Mat3 dN;
  dN.col(0) = dknee[0].cross(k[1] - k[2]) * sign;
  dN.col(1) = dknee[1].cross(k[2] - k[0]) * sign;
  dN.col(2) = dknee[2].cross(k[0] - k[1]) * sign;
  const Mat3 projector = Mat3::Identity() - n * n.transpose();
  const Mat3 dn = projector * dN / area;
  Eigen::RowVector3d dd = k[0].transpose() * dn;
  dd(0) += n.dot(dknee[0]);
  const Mat3 dpos = 2.0 * (n * dd + layer.d * dn);
  Mat3 omega;
  for (int j = 0; j < 3; ++j) omega.col(j) = 2.0 * n.cross(dn.col(j));
  StackJacobian out;
  if (layers == 1) {
    out.top = layer.pose;
    out.linear = dpos;
    out.angular = omega;
    return out;
  }
  const Mat3 &rot1 = layer.pose.R;
  const Vec3 &pos1 = layer.pose.p;
  Mat3 v1;
  for (int j = 0; j < 3; ++j) v1.col(j) = dpos.col(j) - omega.col(j).cross(pos1);
  Mat3 rk = Mat3::Identity(), angular = Mat3::Zero(), spatial = Mat3::Zero();
  Vec3 pk = Vec3::Zero();
  for (int step = 0; step < layers; ++step) {
    const Mat3 w = rk * omega;
    angular += w;
    spatial += rk * v1;
    for (int j = 0; j < 3; ++j) spatial.col(j) += pk.cross(w.col(j));
    pk = pk + rk * pos1;
    rk = rk * rot1;
  }
  for (int j = 0; j < 3; ++j) spatial.col(j) += angular.col(j).cross(pk);
  out.top.p = pk;
  out.top.R = rk;
  out.linear = spatial;
  out.angular = angular;
  return out;
}

// closed_form_jacobian.task_jacobian: d(z, rx, ry)/d(beta).
inline Mat3 task_jacobian(const StackJacobian &jac) {
  const Vec3 r = rotation_vector(jac.top.R);
  const double theta = r.norm();
  const double coef = theta < 1e-6 ? 1.0 / 12.0
                                   : 1.0 / (theta * theta) -
                                         (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  const Mat3 s = skew(r);
  const Mat3 inverse_left = Mat3::Identity() - 0.5 * s + coef * (s * s);
  const Mat3 rates = inverse_left * jac.angular;
  Mat3 out;
  out.row(0) = jac.linear.row(2);
  out.row(1) = rates.row(0);
  out.row(2) = rates.row(1);
  return out;
}

struct Payload {
  bool present = false;
  double mass = 0.0;
  Vec3 offset = Vec3::Zero();
};

constexpr double kGravity = 9.81;  // closed_form_jacobian.GRAVITY: Pinocchio's Model::gravity981

// closed_form_jacobian.holding_torques, reduced to the largest |torque| [N m].
inline double largest_holding_torque(const StackJacobian &jac, const Payload &payload) {
  const Vec3 force(0.0, 0.0, -payload.mass * kGravity);
  const Vec3 lever = jac.top.R * payload.offset;
  const Vec3 moment = lever.cross(force);
  const Eigen::RowVector3d tau =
      -(force.transpose() * jac.linear + moment.transpose() * jac.angular);
  return tau.cwiseAbs().maxCoeff();
}

struct Measure {  // design.evaluate._measure for one input set
  bool ok = false;
  double dexterity = std::numeric_limits<double>::quiet_NaN();
  double torque = std::numeric_limits<double>::quiet_NaN();
};

struct MeasureSettings {
  double margin = 0.1;
  double height_tolerance = 1e-9;   // design.evaluate.TASK_TOLERANCE (times l here)
  double rotation_tolerance = 1e-7;
  Payload payload;
};

// design.evaluate._measure: the input set reaches its task target with the margin.
inline Measure measure(const CoupledStack &st, const double *beta, const double *task,
                       const MeasureSettings &ms, Scratch &scratch) {
  Measure out;
  LayerState &layer = scratch.layer;
  knee_points(beta, st.R, st.l, st.lay, layer.knees);
  const double knee_height = knee_triangle_height(layer.knees) / st.l;
  if (knee_height < st.th.knee_height) return out;
  mirror_layer(st.l, st.th.triangle, layer);
  const StackJacobian jac = stack_jacobian(beta, layer, st.l, st.layers, st.lay);
  Mat3 J = task_jacobian(jac);
  J.row(0) /= st.l;
  Eigen::SelfAdjointEigenSolver<Mat3> solver(J.transpose() * J, Eigen::EigenvaluesOnly);
  const auto &w = solver.eigenvalues();  // ascending
  const double smin = std::sqrt(std::max(w(0), 0.0)), smax = std::sqrt(std::max(w(2), 0.0));
  if (!(smin >= ms.margin && smax * ms.margin <= 1.0)) return out;
  const Sample s = st.classify_posed(beta, knee_height, scratch, true);  // layer computed
  if (s.label != kClosed) return out;
  const Vec3 rv = rotation_vector(s.top.R);
  const bool on_target = std::abs(s.top.p.z() - task[0]) < ms.height_tolerance * st.l &&
                         std::max(std::abs(rv.x() - task[1]), std::abs(rv.y() - task[2])) <
                             ms.rotation_tolerance;
  if (!on_target) return out;
  out.ok = true;
  out.dexterity = smin / smax;
  if (ms.payload.present) out.torque = largest_holding_torque(jac, ms.payload);
  return out;
}

// ---------------------------------------------------------------- the pose family, the IK
constexpr double kPi = 3.14159265358979323846;
constexpr std::int8_t kOk = 0, kTiltTooLarge = 1, kNoMember = 2, kUnreachable = 3;

struct FamilyMember {  // closed_form._family for one target
  std::int8_t status = kOk;
  Vec3 normal = Vec3::Zero();
  Mat3 rot1 = Mat3::Identity();
  double s = 0.0;  // centre distance of each layer
  Pose top;
};

// Each layer turns by theta_1 with N theta_1 = theta (mod 2 pi), the smallest |theta_1|
// first, then the others; the first member with every centre distance > 0 is taken.
inline FamilyMember family_member(double z, double rx, double ry, int layers) {
  FamilyMember out;
  const double theta = std::sqrt(rx * rx + ry * ry);
  if (theta >= kPi) {
    out.status = kTiltTooLarge;
    return out;
  }
  // the axis (rx, ry, 0) / theta = (-sin delta, cos delta, 0), delta = 0 when level
  const double cd = theta > 0.0 ? ry / theta : 1.0, sd = theta > 0.0 ? -rx / theta : 0.0;
  // turns k in -N..N ordered by (|k|, k)
  for (int mag = 0; mag <= layers; ++mag) {
    for (int sign = -1; sign <= 1; sign += 2) {
      if (mag == 0 && sign == 1) continue;
      const int k = sign * mag;
      const double theta1 = (theta + 2.0 * kPi * k) / layers;
      if (!(std::abs(theta1) < kPi)) continue;
      const double phi = 0.5 * theta1, sphi = std::sin(phi);
      const Vec3 n(sphi * cd, sphi * sd, std::cos(phi));
      const Mat3 rot1 = mirror_rotation(n);
      Vec3 direction = n, total = n;
      for (int j = 1; j < layers; ++j) {
        direction = rot1 * direction;
        total += direction;
      }
      const double s = z / total.z();
      if (!(s > 0.0)) continue;
      out.normal = n;
      out.rot1 = rot1;
      out.s = s;
      const Pose layer{s * n, rot1};
      out.top = layer;
      for (int j = 1; j < layers; ++j) out.top = compose(out.top, layer);
      return out;
    }
  }
  out.status = kNoMember;
  return out;
}

inline double wrap_angle(double angle) {  // closed_form._wrap: (-pi, pi]
  double m = std::fmod(kPi - angle, 2.0 * kPi);
  if (m < 0.0) m += 2.0 * kPi;
  return kPi - m;
}

// closed_form.inverse_kinematics after _family: each leg's root on the chosen branch;
// false when a leg's circle misses the knee plane by more than reach_tolerance l.
inline bool leg_inputs(const Vec3 &n, double s, double R, double l, bool outward,
                       double reach_tolerance, const Layout &lay, double *beta) {
  for (int i = 0; i < 3; ++i) {
    const double nu = n.dot(lay.U[i]);
    const double a = -l * nu, b = l * n.z(), c = 0.5 * s - R * nu;
    const double r = std::hypot(a, b);
    if (std::abs(c) - r > reach_tolerance * l) return false;
    const double psi = std::atan2(b, a);
    const double alpha = std::acos(std::clamp(c / r, -1.0, 1.0));
    const double r0 = wrap_angle(psi + alpha), r1 = wrap_angle(psi - alpha);
    const bool first_inward = std::cos(r0) >= std::cos(r1);
    beta[i] = (first_inward != outward) ? r0 : r1;
  }
  return true;
}

// workspace.leg_roots for one leg: both inputs that put its knee in the plane n . x = s/2,
// moved up by 2 pi when below the lower input limit; false when the leg misses it.
inline bool leg_roots(const Vec3 &n, double s, double R, double l, double reach_tolerance,
                      double lower_limit, const Vec3 &u, double roots[2]) {
  const double nu = n.dot(u);
  const double a = -l * nu, b = l * n.z(), c = 0.5 * s - R * nu;
  const double ratio = c / std::hypot(a, b);
  if (!(std::abs(ratio) <= 1.0 + reach_tolerance)) return false;
  const double psi = std::atan2(b, a);
  const double alpha = std::acos(std::clamp(ratio, -1.0, 1.0));
  roots[0] = wrap_angle(psi + alpha);
  roots[1] = wrap_angle(psi - alpha);
  for (int j = 0; j < 2; ++j)
    if (roots[j] < lower_limit) roots[j] += 2.0 * kPi;
  return true;
}

struct Reached {  // design.evaluate.reach for one target
  bool family_failed = false;  // no family member: the caller's numpy path raises
  bool reached = false;
  double beta[3] = {0.0, 0.0, 0.0};
  Measure measure;
};

// design.evaluate.reach for one target (z, rx, ry): the first of the 8 designed-mode
// input sets (roots in itertools.product order) within [lo, hi] that passes measure().
inline Reached reach_target(const CoupledStack &st, const double *task, double lo, double hi,
                            double reach_tolerance, const MeasureSettings &ms,
                            Scratch &scratch) {
  Reached out;
  if (!(task[0] > 0.0 && std::hypot(task[1], task[2]) < kPi)) return out;
  const FamilyMember member = family_member(task[0], task[1], task[2], st.layers);
  if (member.status != kOk) {
    out.family_failed = true;
    return out;
  }
  double roots[3][2];
  for (int i = 0; i < 3; ++i)
    if (!leg_roots(member.normal, member.s, st.R, st.l, reach_tolerance, lo, st.lay.U[i],
                   roots[i]))
      return out;
  for (int pick = 0; pick < 8; ++pick) {
    double beta[3];
    bool valid = true;
    for (int i = 0; i < 3; ++i) {
      beta[i] = roots[i][(pick >> (2 - i)) & 1];
      valid &= std::isfinite(beta[i]) && beta[i] >= lo && beta[i] <= hi;
    }
    if (!valid) continue;
    const Measure m = measure(st, beta, task, ms, scratch);
    if (m.ok) {
      out.reached = true;
      std::copy(beta, beta + 3, out.beta);
      out.measure = m;
      return out;
    }
  }
  return out;
}

// ---------------------------------------------------------------- the cold-start prediction
// Stack.predict (rsrkit.rsr.stack; its numpy fallback is closed_form.design_poses): each
// layer in its designed (mirror) mode at its inputs (layer_state above), the layers
// composed (coupled: every layer with the first layer's inputs), and the configuration
// that puts each platform's floating joint there, every platform-side revolute at minus
// its input. A degenerate knee triangle, or inputs that are not finite, give none. The
// native forward-kinematics engine calls it through rsrkit/core/solve/native/predictor.hpp
// (interface(); kernels_module.cpp wraps it in the capsule); Stack.predict calls it
// directly.
struct PredictedLayer {
  std::array<long long, 3> input_q{}, passive_q{};  // q indices of the revolutes
  int joint = 0, parent = 0;  // the platform's floating joint and its parent joint
  long long idx_q = 0;        // the floating joint's 7 coordinates (x y z, quaternion x y z w)
  Pose frame_inverse;         // inverse of the platform frame's placement in that joint
  Pose joint_placement;       // model.jointPlacements[joint]
};

inline Pose pose_of_matrix(const double *m) {  // a row-major 4 x 4 placement
  Pose out;
  for (int i = 0; i < 3; ++i) {
    out.p(i) = m[4 * i + 3];
    for (int j = 0; j < 3; ++j) out.R(i, j) = m[4 * i + j];
  }
  return out;
}

inline Pose inverse(const Pose &a) {
  const Mat3 t = a.R.transpose();
  return {-(t * a.p), t};
}

inline Pose act_inv(const Pose &a, const Pose &b) {  // inverse(a) * b, as Pinocchio's actInv
  const Mat3 t = a.R.transpose();
  return {t * (b.p - a.p), t * b.R};
}

struct StackPrediction {
  double R = 0.0, l = 0.0, triangle = 1e-6;  // triangle: closed_form.KNEE_TRIANGLE_TOLERANCE
  bool coupled = true;                       // every layer takes motors 0-2 (else 3 each)
  Layout lay;
  int motors = 3, nq = 0;                    // sizes of the motor vector and of q
  std::vector<PredictedLayer> layers;

  // q (the home configuration on entry) at these motor values; false: no prediction.
  bool predict(const double *beta_all, double *q) const {
    for (int k = 0; k < motors; ++k)
      if (!std::isfinite(beta_all[k])) return false;
    LayerState layer;
    Pose platform;
    std::vector<std::pair<int, Pose>> world{{0, Pose()}};  // joint id -> its frame in world
    world.reserve(layers.size() + 1);
    for (std::size_t k = 0; k < layers.size(); ++k) {
      const double *beta = beta_all + (coupled ? 0 : 3 * k);
      if (k == 0 || !coupled) {
        layer_state(beta, R, l, triangle, lay, layer);
        if (layer.degenerate) return false;
      }
      platform = k == 0 ? layer.pose : compose(platform, layer.pose);
      const PredictedLayer &at = layers[k];
      for (int i = 0; i < 3; ++i) {
        q[at.input_q[i]] = beta[i];
        q[at.passive_q[i]] = -beta[i];
      }
      const Pose joint_world = compose(platform, at.frame_inverse);
      const Pose *parent = nullptr;
      for (const auto &entry : world)
        if (entry.first == at.parent) parent = &entry.second;
      if (parent == nullptr) return false;
      const Pose local = act_inv(compose(*parent, at.joint_placement), joint_world);
      const Eigen::Quaterniond quat(local.R);
      for (int i = 0; i < 3; ++i) q[at.idx_q + i] = local.p(i);
      for (int i = 0; i < 4; ++i) q[at.idx_q + 3 + i] = quat.coeffs()(i);
      world.emplace_back(at.joint, joint_world);
    }
    return true;
  }

  // The engine's handle on this prediction (predictor.hpp), valid while it lives.
  rsrkit_predictor interface() const {
    auto call = [](const void *self, const double *m, double *q) {
      return static_cast<const StackPrediction *>(self)->predict(m, q) ? 1 : 0;
    };
    return {RSRKIT_PREDICTOR_VERSION, motors, nq, call, this};
  }
};

}  // namespace rsrkit_rsr
