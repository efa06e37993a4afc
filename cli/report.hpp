#pragma once
/// \file report.hpp
/// The HTML report of the tool's figures: the library's report/html_report.hpp under the names
/// the subcommands use.

#include "report/html_report.hpp"

namespace pmloci::cli {

using report::broken_links;
using report::html_escape;
using report::html_links;
using report::Report;

}  // namespace pmloci::cli
