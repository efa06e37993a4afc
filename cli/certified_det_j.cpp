#include "cli/certified_det_j.hpp"

#include <memory>

#include "geometry/exact/type2_predicate.hpp"

namespace pmloci::cli {

loci::DetJDeciderFactory exact_det_j_factory() {
  return [](const geometry::Mechanism& m) -> loci::DetJDecider {
    auto predicate = std::make_shared<const geometry::exact::Type2Predicate>(m);
    return [predicate](const geometry::Pose& pose) {
      const auto d = predicate->sign_det_J(pose);
      if (!d) return loci::DetJDecision{loci::DetJDecision::Status::undefined, 0};
      return loci::DetJDecision{loci::DetJDecision::Status::decided, d->sign};
    };
  };
}

}  // namespace pmloci::cli
