#include "loci/locus_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/LU>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/check.hpp"

namespace pmloci::loci {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

Matrix6 basis_at(const std::vector<geometry::LineBasisLeg<double>>& legs,
                 const Eigen::Vector3d& p, const Eigen::Matrix3d& Q) {
  const auto lines = geometry::actuated_line_basis<double>(legs, p, Q);
  Matrix6 M;
  for (int r = 0; r < 6; ++r) M.row(r) = lines[static_cast<std::size_t>(r)].coordinates().transpose();
  return M;
}

}  // namespace

Type2Surface::Type2Surface(const geometry::Mechanism& m, ActuationCase c,
                           const Eigen::Matrix3d& Q)
    : case_(c) {
  geometry::Mechanism copy = m;
  geometry::set_actuation(copy, c == ActuationCase::case1
                                    ? std::vector<geometry::Joint>{geometry::Joint::theta2,
                                                                   geometry::Joint::theta3}
                                    : std::vector<geometry::Joint>{geometry::Joint::theta1,
                                                                   geometry::Joint::delta_theta3});
  PMLOCI_CHECK_ARG(copy.actuated_count() == 6,
                   "Type2Surface(): the mechanism must have 3 actuated legs (6 actuated joints), "
                   "got " << copy.actuated_count() << " actuated joints");
  const auto legs = geometry::line_basis_legs<double>(copy);
  M0_ = basis_at(legs, Eigen::Vector3d::Zero(), Q);
  for (int k = 0; k < 3; ++k) {
    // Rows are affine in p: the difference with the unit step is the exact coefficient (up to
    // rounding of the two evaluations).
    Mk_[k] = basis_at(legs, Eigen::Vector3d::Unit(k), Q) - M0_;
  }
}

Matrix6 Type2Surface::basis_matrix(const Eigen::Vector3d& p) const {
  return M0_ + p.x() * Mk_[0] + p.y() * Mk_[1] + p.z() * Mk_[2];
}

double Type2Surface::value(const Eigen::Vector3d& p) const {
  return basis_matrix(p).partialPivLu().determinant();
}

Eigen::Vector3d Type2Surface::gradient(const Eigen::Vector3d& p) const {
  const Matrix6 M = basis_matrix(p);
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (Mk_[k].isZero(0.0)) continue;
    for (int r = 0; r < 6; ++r) {
      if (Mk_[k].row(r).isZero(0.0)) continue;
      Matrix6 R = M;
      R.row(r) = Mk_[k].row(r);
      g[k] += R.partialPivLu().determinant();
    }
  }
  return g;
}

bool Type2Surface::is_vertical_cylinder() const { return Mk_[2].isZero(0.0); }

ImplicitFunction Type2Surface::function() const {
  auto self = std::make_shared<const Type2Surface>(*this);
  return {[self](const Eigen::Vector3d& p) { return self->value(p); },
          [self](const Eigen::Vector3d& p) { return self->gradient(p); }};
}

ImplicitFunction shell_workspace_function(const std::vector<LegShell>& shells) {
  PMLOCI_CHECK_ARG(!shells.empty(), "shell_workspace_function(): no shells");
  auto s = std::make_shared<const std::vector<LegShell>>(shells);
  // The active term: its value and the unit direction from the centre.
  struct Active {
    double value;
    Eigen::Vector3d gradient;
  };
  auto evaluate = [s](const Eigen::Vector3d& p) {
    Active best{-std::numeric_limits<double>::infinity(), Eigen::Vector3d::UnitZ()};
    for (const LegShell& shell : *s) {
      const Eigen::Vector3d d = p - shell.centre;
      const double n = d.norm();
      const Eigen::Vector3d u = n > 0.0 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::UnitZ();
      if (shell.r_in - n > best.value) best = {shell.r_in - n, -u};
      if (n - shell.r_out > best.value) best = {n - shell.r_out, u};
    }
    return best;
  };
  return {[evaluate](const Eigen::Vector3d& p) { return evaluate(p).value; },
          [evaluate](const Eigen::Vector3d& p) { return evaluate(p).gradient; }};
}

AxisBox shell_workspace_bounds(const std::vector<LegShell>& shells) {
  PMLOCI_CHECK_ARG(!shells.empty(), "shell_workspace_bounds(): no shells");
  AxisBox b;
  b.min = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  b.max = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  for (const LegShell& s : shells) {
    b.min = b.min.cwiseMax(s.centre - Eigen::Vector3d::Constant(s.r_out));
    b.max = b.max.cwiseMin(s.centre + Eigen::Vector3d::Constant(s.r_out));
  }
  return b;
}

ImplicitFunction box_function(const AxisBox& box) {
  for (int k = 0; k < 3; ++k) {
    PMLOCI_CHECK_ARG(std::isfinite(box.min[k]) && std::isfinite(box.max[k]) &&
                         box.min[k] < box.max[k],
                     "box_function(): expected finite min < max in axis " << k << ", got ["
                                                                          << box.min[k] << ", "
                                                                          << box.max[k] << "]");
  }
  auto evaluate = [box](const Eigen::Vector3d& p, Eigen::Vector3d* g) {
    double best = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      if (box.min[k] - p[k] > best) {
        best = box.min[k] - p[k];
        if (g) *g = -Eigen::Vector3d::Unit(k);
      }
      if (p[k] - box.max[k] > best) {
        best = p[k] - box.max[k];
        if (g) *g = Eigen::Vector3d::Unit(k);
      }
    }
    return best;
  };
  return {[evaluate](const Eigen::Vector3d& p) { return evaluate(p, nullptr); },
          [evaluate](const Eigen::Vector3d& p) {
            Eigen::Vector3d g = Eigen::Vector3d::UnitZ();
            evaluate(p, &g);
            return g;
          }};
}

ImplicitFunction intersection_function(const std::vector<ImplicitFunction>& functions) {
  PMLOCI_CHECK_ARG(!functions.empty(), "intersection_function(): no functions");
  auto f = std::make_shared<const std::vector<ImplicitFunction>>(functions);
  auto argmax = [f](const Eigen::Vector3d& p, double* value) {
    std::size_t best = 0;
    double v = (*f)[0].value(p);
    for (std::size_t k = 1; k < f->size(); ++k) {
      const double w = (*f)[k].value(p);
      if (w > v) {
        v = w;
        best = k;
      }
    }
    if (value) *value = v;
    return best;
  };
  return {[argmax](const Eigen::Vector3d& p) {
            double v = 0.0;
            argmax(p, &v);
            return v;
          },
          [f, argmax](const Eigen::Vector3d& p) { return (*f)[argmax(p, nullptr)].gradient(p); }};
}

AxisBox intersect_boxes(const AxisBox& a, const AxisBox& b) {
  return AxisBox{a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)};
}

}  // namespace pmloci::loci
