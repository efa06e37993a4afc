#pragma once
/// \file certified_det_j.hpp
/// The certified sign of det J with an exact stage, for the commands: the decider factory of
/// loci/det_j_decision.hpp backed by geometry::exact::Type2Predicate::sign_det_J (interval filter
/// under protected rounding, exact rational fallback), so every decision is exact.

#include "loci/det_j_decision.hpp"

namespace pmloci::cli {

/// The factory: one Type2Predicate per mechanism. Decisions are never undecided; undefined where
/// det J is not defined (a leg cannot close, Type I, above the base).
loci::DetJDeciderFactory exact_det_j_factory();

}  // namespace pmloci::cli
