#pragma once
/// \file check.hpp
/// Argument checks for the public API: a caller's mistake throws std::invalid_argument with the
/// function name, what was expected and what was given.

#include <sstream>
#include <stdexcept>
#include <string>

/// Throws std::invalid_argument("<function>(): <message>") when `cond` is false.
/// `msg` is a stream expression: PMLOCI_CHECK_ARG(l > 0, "l1 must be > 0, got " << l).
#define PMLOCI_CHECK_ARG(cond, msg)                                   \
  do {                                                                \
    if (!(cond)) {                                                    \
      std::ostringstream pmloci_check_stream_;                        \
      pmloci_check_stream_ << __func__ << "(): " << msg;              \
      throw std::invalid_argument(pmloci_check_stream_.str());        \
    }                                                                 \
  } while (false)

#ifndef NDEBUG
#include <cassert>
#define PMLOCI_ASSERT(cond) assert(cond)
#else
#define PMLOCI_ASSERT(cond) ((void)0)
#endif
