/// \file dexterity_command.cpp
/// `pmloci dexterity MECH.json [--orientation phi,theta,psi] [--z Z] [--half-width W] [--n N]
/// [--out DIR]`: the dexterity map of loci/dexterity_map.hpp (Fig. 3.9) as CSV, JSON summary and
/// a figure with a colour bar.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/defaults.hpp"
#include "loci/dexterity_map.hpp"
#include "plotting/dexterity_figure.hpp"

namespace pmloci::cli {

namespace {

using geometry::AngleUnit;
using geometry::LengthUnit;
/// Defaults (section 3.5, Fig. 3.9): z = 200 mm, (15, 0, 0) deg, half width 300 mm.
const OrientationDefault kOrientation{{15, 0, 0}, AngleUnit::degree};
const LengthDefault kZ{200, LengthUnit::millimetre}, kHalfWidth{300, LengthUnit::millimetre};

struct DexterityOptions {
  std::string mechanism;
  std::string orientation, z, half_width;  ///< empty: the defaults above
  int n = 101;
  std::string out = "pmloci-dexterity";
  CommonOptions common;
};

void run(DexterityOptions o) {
  const Context context = make_context(o.mechanism, o.common);
  o.orientation = text_or_default(o.orientation, kOrientation, context);
  o.z = text_or_default(o.z, kZ, context);
  o.half_width = text_or_default(o.half_width, kHalfWidth, context);
  const std::string len = length_name(context.units), ang = angle_name(context.units);
  const OrientationInput orientation = parse_orientation(o.orientation, "--orientation", context);
  const geometry::EulerAngles& e = orientation.angles;
  const std::array<double, 3>& a = orientation.given;
  const double z = in_length(parse_number(o.z, "--z", "a height in " + len), context.units);
  const double w =
      in_length(parse_number(o.half_width, "--half-width", "a length > 0 in " + len), context.units);
  if (!(w > 0.0)) throw usage_error("--half-width: expected a length > 0 in " + len);
  if (o.n < 2 || o.n > 1001) throw usage_error("--n: expected an integer in [2, 1001]");
  const loci::DexterityMap map = loci::dexterity_map(
      context.mechanism, rotation_from_angles(e, context.euler), z, {0.0, 0.0}, w, o.n);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw runtime_failure("--out: cannot create directory \"" + o.out + "\": " + ec.message());
  std::string csv = csv_line({"x[" + len + "]", "y[" + len + "]", "dexterity"});
  for (std::size_t i = 0; i < map.x.size(); ++i) {
    for (std::size_t j = 0; j < map.y.size(); ++j) {
      const double v = map.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      csv += csv_line({csv_number(out_length(map.x[i], context.units)),
                       csv_number(out_length(map.y[j], context.units)),
                       std::isnan(v) ? std::string("") : csv_number(v)});
    }
  }
  const std::string csv_path = (std::filesystem::path(o.out) / "dexterity.csv").string();
  write_file_atomically(csv_path, csv);
  Json j = json_header("dexterity", context);
  j["definition"] = "sigma_min / sigma_max of [J_p, J_omega / L], L = characteristic length";
  j["characteristic_length"] = out_length(context.mechanism.characteristic_length, context.units);
  j["z"] = out_length(z, context.units);
  j["orientation"] = {{"phi", a[0]}, {"theta", a[1]}, {"psi", a[2]}};
  j["grid"] = {{"n", o.n}, {"half_width", out_length(w, context.units)}};
  j["reachable_nodes"] = map.reachable;
  j["mean"] = map.mean;
  j["min"] = map.min;
  j["max"] = map.max;
  write_file_atomically((std::filesystem::path(o.out) / "dexterity.json").string(), j.dump(2) + "\n");
  const plotting::DexterityFigure f = plotting::plot_dexterity_map(
      map, o.out, "dexterity",
      context.mechanism.name + ", z = " + o.z + " " + len + ", (phi, theta, psi) = (" +
          o.orientation + ") " + ang);
  std::cout << "pmloci dexterity: " << map.reachable << " reachable nodes, mean " << map.mean
            << ", min " << map.min << ", max " << map.max << "; wrote " << csv_path << ", "
            << f.png << "\n";
}

}  // namespace

void add_dexterity_command(CLI::App& app) {
  auto o = std::make_shared<DexterityOptions>();
  CLI::App* sub = app.add_subcommand(
      "dexterity",
      "Dexterity map on an (x, y) grid at height --z and one orientation (Fig. 3.9): CSV, JSON "
      "summary, and a figure with a colour bar");
  sub->add_option("mechanism", o->mechanism, "Mechanism file (JSON)")->required();
  sub->add_option("--orientation", o->orientation,
                  "phi,theta,psi in the angle unit (default " + describe(kOrientation) + ")");
  sub->add_option("--z", o->z, "Height in the length unit (default " + describe(kZ) + ")");
  sub->add_option("--half-width", o->half_width,
                  "Half width of the square grid centred on the z axis, length unit (default " +
                      describe(kHalfWidth) + ")");
  sub->add_option("--n", o->n, "Nodes per side (default 101)");
  sub->add_option("--out", o->out, "Output directory (default pmloci-dexterity)");
  add_model_options(*sub, o->common);
  sub->callback([o] { run(*o); });
}

}  // namespace pmloci::cli
