#pragma once
/// \file actuated_line_basis.hpp
/// Polynomial bases of the actuated lines: the one templated source of truth for the lines of
/// the actuated joints, used with double, GiNaC::ex, exact rationals and intervals.
///
/// Each leg's actuated lines pass through P_i5 = p + Q b_i. Their span does not depend on the IK
/// angles, only on s_i = p + Q b_i - p_i0, which is polynomial in (p, Q):
/// - any two of theta2, theta3, delta_theta3 (thesis case 1 is {theta2, theta3}): the flat pencil
///   at P_i5 in the vertical leg plane Delta_i, basis directions h_i = (s_ix, s_iy, 0), k = (0,0,1);
/// - theta1 alone: u_i = (s_iy, -s_ix, 0); delta_theta3 alone: s_i;
/// - {theta1, delta_theta3} (thesis case 2, eq. (4.30)): u_i and s_i.
/// theta1 with theta2 or theta3, and theta2 or theta3 alone, have no such basis (their lines need
/// the IK angles); actuated_line_basis() rejects them.
///
/// With rows in the order of actuated_joints() (pencil legs: h_i in the first slot, k in the
/// second), det(A) = det(basis) * prod_i det(T_i) where T_i maps the basis to the leg's rows of A
/// (eqs. (4.5), (4.30)): det T_i = -sin(Dth_i3) / rho_i for {theta2, theta3}, 1 for case 2.

#include <vector>

#include <Eigen/Core>

#include "geometry/check.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/plucker_line.hpp"

namespace pmloci::geometry {

/// The attachment points of one leg in scalar type S and its actuated joints.
template <class S>
struct LineBasisLeg {
  Eigen::Matrix<S, 3, 1> base;      ///< p_i0, fixed frame
  Eigen::Matrix<S, 3, 1> platform;  ///< b_i, platform frame
  std::vector<Joint> actuated;
};

/// The legs of `m` converted to scalar type S (S must be constructible from double).
template <class S>
std::vector<LineBasisLeg<S>> line_basis_legs(const Mechanism& m) {
  std::vector<LineBasisLeg<S>> legs;
  for (const Leg& leg : m.legs) {
    legs.push_back(LineBasisLeg<S>{leg.base.template cast<S>(), leg.platform.template cast<S>(),
                                   leg.actuated});
  }
  return legs;
}

/// Polynomial Plücker vectors spanning each leg's actuated lines, moments about C (the rows of a
/// denominator-free A, eq. (4.12)), in the row order of actuated_joints(). See the file comment.
/// @param p position of C, fixed frame; @param Q rotation (any exact or symbolic 3 x 3 with
/// Q^T Q = I). @throws std::invalid_argument for a leg whose actuation has no polynomial basis.
template <class S>
std::vector<PluckerLineT<S>> actuated_line_basis(const std::vector<LineBasisLeg<S>>& legs,
                                                 const Eigen::Matrix<S, 3, 1>& p,
                                                 const Eigen::Matrix<S, 3, 3>& Q) {
  using V = Eigen::Matrix<S, 3, 1>;
  std::vector<std::vector<V>> directions(legs.size());
  std::vector<V> qb(legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const LineBasisLeg<S>& leg = legs[i];
    qb[i] = Q * leg.platform;
    const V s = p + qb[i] - leg.base;
    const V h(s[0], s[1], S(0)), k(S(0), S(0), S(1)), u(s[1], -s[0], S(0));
    auto has = [&](Joint j) {
      for (Joint a : leg.actuated) {
        if (a == j) return true;
      }
      return false;
    };
    const bool t1 = has(Joint::theta1), d3 = has(Joint::delta_theta3);
    const std::size_t n = leg.actuated.size();
    if (n == 2 && !t1) {
      directions[i] = {h, k};  // flat pencil at P_i5 in Delta_i
    } else if (n == 2 && t1 && d3) {
      directions[i] = leg.actuated[0] == Joint::theta1 ? std::vector<V>{u, s}
                                                       : std::vector<V>{s, u};
    } else if (n == 1 && t1) {
      directions[i] = {u};
    } else if (n == 1 && d3) {
      directions[i] = {s};
    } else if (n != 0) {
      PMLOCI_CHECK_ARG(false, "leg " << i << ": the actuation {"
                                     << to_string(leg.actuated[0])
                                     << (n == 2 ? ", " + to_string(leg.actuated[1]) : "")
                                     << "} has no polynomial line basis (it needs the IK angles)");
    }
  }
  std::vector<PluckerLineT<S>> lines;
  for (std::size_t slot = 0; slot < 2; ++slot) {
    for (std::size_t i = 0; i < legs.size(); ++i) {
      if (directions[i].size() <= slot) continue;
      const V& w = directions[i][slot];
      lines.push_back(PluckerLineT<S>{w, qb[i].cross(w)});
    }
  }
  return lines;
}

}  // namespace pmloci::geometry
