#include "dynamics/lagrange_dynamics.hpp"

#include <array>
#include <cmath>

#include <Eigen/LU>

#include "dynamics/detail/dual.hpp"
#include "geometry/check.hpp"

namespace pmloci::dynamics {
namespace {

using detail::Dual;

template <class S>
using V3 = std::array<S, 3>;
template <class S>
using M3 = std::array<V3<S>, 3>;  // columns

template <class S>
V3<S> add(const V3<S>& x, const V3<S>& y) { return {x[0] + y[0], x[1] + y[1], x[2] + y[2]}; }
template <class S>
V3<S> scale(const S& s, const V3<S>& x) { return {s * x[0], s * x[1], s * x[2]}; }
template <class S>
S dot(const V3<S>& x, const V3<S>& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; }
template <class S>
V3<S> cross(const V3<S>& x, const V3<S>& y) {
  return {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
}
template <class S>
V3<S> mul(const M3<S>& r, const V3<S>& x) {  // r x, r given by columns
  return add(add(scale(x[0], r[0]), scale(x[1], r[1])), scale(x[2], r[2]));
}
template <class S>
V3<S> constant(const Eigen::Vector3d& v) { return {S(v.x()), S(v.y()), S(v.z())}; }

/// Position-level state of one body: rotation (columns) and centre of mass.
template <class S>
struct BodyPlacement {
  M3<S> R;
  V3<S> com;
  const RigidBodyInertia* inertia = nullptr;
};

/// Positions of every body and (cos, sin) of every actuated joint at q = (p, phi).
template <class S>
void place(const geometry::Mechanism& m, const InertialModel& model, const V3<S>& p,
           const V3<S>& phi, const Eigen::Matrix3d& Q0, std::vector<BodyPlacement<S>>& bodies,
           std::array<std::array<S, 2>, 6>& joints) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S one(1.0), zero(0.0);
  // Q = Rx(phi1) Ry(phi2) Rz(phi3) Q0, as columns.
  const S ca = cos(phi[0]), sa = sin(phi[0]), cb = cos(phi[1]), sb = sin(phi[1]),
          cc = cos(phi[2]), sc = sin(phi[2]);
  const M3<S> rx{V3<S>{one, zero, zero}, V3<S>{zero, ca, sa}, V3<S>{zero, -sa, ca}};
  const M3<S> ry{V3<S>{cb, zero, -sb}, V3<S>{zero, one, zero}, V3<S>{sb, zero, cb}};
  const M3<S> rz{V3<S>{cc, sc, zero}, V3<S>{-sc, cc, zero}, V3<S>{zero, zero, one}};
  auto rot = [&](const V3<S>& x) { return mul(rx, mul(ry, mul(rz, x))); };
  M3<S> Q;
  for (int c = 0; c < 3; ++c) Q[c] = rot(constant<S>(Q0.col(c)));

  bodies.clear();
  bodies.push_back({Q, add(p, mul(Q, constant<S>(model.platform.com))), &model.platform});
  std::array<std::array<std::array<S, 2>, 4>, 6> leg_joints;  // per leg: theta1, 2, 3, delta
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const geometry::Leg& leg = m.legs[i];
    const V3<S> p0 = constant<S>(leg.base);
    const V3<S> s = add(add(p, mul(Q, constant<S>(leg.platform))), scale(S(-1.0), p0));  // (2.1)
    const S rho = sqrt(s[0] * s[0] + s[1] * s[1]);
    const S s1 = -s[0] / rho, c1 = s[1] / rho;                                      // (2.6), (2.7)
    const S m2 = dot(s, s);
    const double l1 = leg.l1, l5 = leg.l5;
    const S cd = (m2 - (l5 * l5 + l1 * l1)) / (2.0 * l1 * l5);                     // (2.9)
    const S sd = sqrt(1.0 - cd * cd);                                                // (2.10)
    const S a = l1 * cd + l5, c = l1 * sd;
    const S c2 = (a * rho + c * s[2]) / m2, s2 = (a * s[2] - c * rho) / m2;         // (2.14)
    const S c3 = c2 * cd - s2 * sd, s3 = s2 * cd + c2 * sd;
    const V3<S> xp{c1, s1, zero}, e1{-s1, c1, zero}, z{zero, zero, one};
    const V3<S> n3{-s1 * c2, c1 * c2, s2}, n2{-s1 * c3, c1 * c3, s3};
    const M3<S> r1{xp, e1, z}, r2{xp, n3, cross(xp, n3)}, r3{xp, n2, cross(xp, n2)};
    const V3<S> o2 = add(p0, scale(S(leg.l2), n3)), o1 = add(p0, scale(S(l1), n2));
    const std::array<const M3<S>*, 5> rots{&r1, &r2, &r3, &r3, &r2};
    const std::array<const V3<S>*, 5> origins{&p0, &p0, &p0, &o2, &o1};
    for (std::size_t r = 0; r < kMembersPerLeg; ++r) {
      const RigidBodyInertia& in = model.legs[i][r];
      bodies.push_back({*rots[r], add(*origins[r], mul(*rots[r], constant<S>(in.com))), &in});
    }
    if (i < leg_joints.size()) leg_joints[i] = {{{c1, s1}, {c2, s2}, {c3, s3}, {cd, sd}}};
  }
  const std::vector<geometry::ActuatedJoint> act = geometry::actuated_joints(m);
  for (std::size_t a = 0; a < act.size() && a < 6; ++a) {
    joints[a] = leg_joints[static_cast<std::size_t>(act[a].leg)][static_cast<std::size_t>(act[a].joint)];
  }
}

/// T and V (and the actuated joint rates) along x + eps0 x_dot, in the scalar B of the dual parts.
template <class B>
struct EnergyTerms {
  B T, V;
  std::array<B, 6> theta_dot;
};

template <class B>
EnergyTerms<B> energy_terms(const geometry::Mechanism& m, const InertialModel& model,
                            const Eigen::Matrix3d& Q0, const std::array<Dual<B>, 6>& x) {
  using A = Dual<B>;
  std::vector<BodyPlacement<A>> bodies;
  std::array<std::array<A, 2>, 6> joints;
  place<A>(m, model, V3<A>{x[0], x[1], x[2]}, V3<A>{x[3], x[4], x[5]}, Q0, bodies, joints);
  EnergyTerms<B> out{B(0.0), B(0.0), {}};
  for (const BodyPlacement<A>& body : bodies) {
    const RigidBodyInertia& in = *body.inertia;
    const V3<B> v{body.com[0].b, body.com[1].b, body.com[2].b};
    // Body-frame angular velocity: [w_b]x = R^T R_dot; w_b = (col1 . dcol2, col2 . dcol0, col0 . dcol1).
    auto val = [&](int c) { return V3<B>{body.R[c][0].a, body.R[c][1].a, body.R[c][2].a}; };
    auto der = [&](int c) { return V3<B>{body.R[c][0].b, body.R[c][1].b, body.R[c][2].b}; };
    const V3<B> wb{dot(val(2), der(1)), dot(val(0), der(2)), dot(val(1), der(0))};
    B iw[3];
    for (int r = 0; r < 3; ++r) {
      iw[r] = in.inertia(r, 0) * wb[0] + in.inertia(r, 1) * wb[1] + in.inertia(r, 2) * wb[2];
    }
    out.T += 0.5 * in.mass * dot(v, v) + 0.5 * (wb[0] * iw[0] + wb[1] * iw[1] + wb[2] * iw[2]);
    out.V += -in.mass * (model.gravity.x() * body.com[0].a + model.gravity.y() * body.com[1].a +
                         model.gravity.z() * body.com[2].a);
  }
  for (std::size_t a = 0; a < 6; ++a) {
    const A& c = joints[a][0];
    const A& s = joints[a][1];
    out.theta_dot[a] = c.a * s.b - s.a * c.b;  // d/dt atan2(s, c) with c^2 + s^2 = 1
    const ActuatorModel& act = model.actuators[a];
    out.T += 0.5 * act.gear_ratio * act.gear_ratio * act.rotor_inertia * out.theta_dot[a] *
             out.theta_dot[a];
  }
  return out;
}

struct Coordinates {
  Vector6 q, qd, qdd;
};

Coordinates coordinates(const PlatformState& st) {
  Coordinates c;
  const Eigen::Vector3d& w = st.angular_velocity;
  c.q << st.pose.p, 0.0, 0.0, 0.0;
  c.qd << st.velocity, w;
  c.qdd << st.acceleration,
      st.angular_acceleration - Eigen::Vector3d(w.y() * w.z(), -w.x() * w.z(), w.x() * w.y());
  return c;
}

void check_reachable(const geometry::Mechanism& m, const PlatformState& st) {
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const geometry::LegKinematics k = geometry::solve_leg_ik(m.legs[i], st.pose);
    PMLOCI_CHECK_ARG(k.status == geometry::LegStatus::ok && k.sin_delta > 0.0,
                     "leg " << i + 1 << " cannot reach the pose (" << to_string(k.status) << ")");
  }
}

}  // namespace

Vector6 lagrange_inverse_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                                  const PlatformState& st) {
  PMLOCI_CHECK_ARG(m.actuated_count() == 6, "the dynamics needs 6 actuated joints");
  check_reachable(m, st);
  using C = Dual<double>;  // eps2: the time direction
  using B = Dual<C>;       // eps1: the coordinate direction k
  const Coordinates co = coordinates(st);
  Vector6 E;
  Matrix6 dtheta_dq;  // rows: actuated joints, columns: q_k
  Vector6 theta_dot;
  for (int k = 0; k < 6; ++k) {
    // d/dt dT/dq_dot_k: x = q + eps2 q_dot + eps0 (q_dot + eps1 e_k + eps2 q_ddot).
    std::array<Dual<B>, 6> x;
    for (int i = 0; i < 6; ++i) {
      x[static_cast<std::size_t>(i)] =
          Dual<B>(B(C(co.q[i], co.qd[i]), C(0.0, 0.0)),
                  B(C(co.qd[i], co.qdd[i]), C(i == k ? 1.0 : 0.0, 0.0)));
    }
    const EnergyTerms<B> ta = energy_terms<B>(m, model, st.pose.Q, x);
    // dT/dq_k and dV/dq_k: x = q + eps1 e_k + eps0 q_dot.
    for (int i = 0; i < 6; ++i) {
      x[static_cast<std::size_t>(i)] = Dual<B>(B(C(co.q[i], 0.0), C(i == k ? 1.0 : 0.0, 0.0)),
                                               B(C(co.qd[i], 0.0), C(0.0, 0.0)));
    }
    const EnergyTerms<B> tb = energy_terms<B>(m, model, st.pose.Q, x);
    E[k] = ta.T.b.b - tb.T.b.a + tb.V.b.a;
    for (int a = 0; a < 6; ++a) {
      dtheta_dq(a, k) = ta.theta_dot[static_cast<std::size_t>(a)].b.a;  // d theta_dot / d q_dot_k
      theta_dot[a] = ta.theta_dot[static_cast<std::size_t>(a)].a.a;
    }
  }
  Vector6 tau = dtheta_dq.transpose().partialPivLu().solve(E);
  for (Eigen::Index a = 0; a < 6; ++a) {
    const ActuatorModel& act = model.actuators[static_cast<std::size_t>(a)];
    tau[a] += act.coulomb * smooth_sign(theta_dot[a], model.coulomb_velocity) +
              act.viscous * theta_dot[a];
  }
  return tau;
}

Energy lagrange_energy(const geometry::Mechanism& m, const InertialModel& model,
                       const PlatformState& st) {
  check_reachable(m, st);
  using C = Dual<double>;
  using B = Dual<C>;
  const Coordinates co = coordinates(st);
  std::array<Dual<B>, 6> x;
  for (int i = 0; i < 6; ++i) {
    x[static_cast<std::size_t>(i)] =
        Dual<B>(B(C(co.q[i], 0.0), C(0.0, 0.0)), B(C(co.qd[i], 0.0), C(0.0, 0.0)));
  }
  const EnergyTerms<B> t = energy_terms<B>(m, model, st.pose.Q, x);
  return {t.T.a.a, t.V.a.a};
}

}  // namespace pmloci::dynamics
