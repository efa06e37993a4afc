/// \file bind_stiffness.cpp
/// Stiffness matrices of the five-bar manipulator by virtual springs (stiffness paper, eq. (13)).
#include <pybind11/stl.h>

#include <limits>

#include "convert.hpp"
#include "geometry/data_dir.hpp"
#include "stiffness/chain_io.hpp"
#include "stiffness/five_bar_stiffness.hpp"

namespace pmloci::python {
namespace g = pmloci::geometry;
namespace s = pmloci::stiffness;

void bind_stiffness(py::module_& m) {
  m.def(
      "stiffness",
      [](const g::Mechanism& mech, const Array& poses_in, const py::object& units, const py::object& model_path,
         const std::string& euler) {
        const g::Units u = resolve_units(mech, units);
        const std::vector<g::Pose> poses = poses_from_array(poses_in, u, euler);
        const std::string path = model_path.is_none()
                                     ? (g::data_dir() / "stiffness" / "five_bar_prototype.json").string()
                                     : model_path.cast<std::string>();
        const s::FiveBarStiffnessModel model = s::load_five_bar_model(path);
        const double mpl = g::metres_per(u.length);
        const auto n = static_cast<py::ssize_t>(poses.size());
        py::array_t<bool> reachable(n);
        auto K = new_array({n, 6, 6});
        {
          auto r = reachable.mutable_unchecked<1>();
          auto k = K.mutable_unchecked<3>();
          py::gil_scoped_release release;
          for (py::ssize_t i = 0; i < n; ++i) {
            s::Matrix6 Ki;
            const bool ok = s::five_bar_stiffness(mech, model, poses[static_cast<std::size_t>(i)], Ki);
            r(i) = ok;
            for (int a = 0; a < 6; ++a)
              for (int b = 0; b < 6; ++b) {
                // [N/m, N/rad; N, N m/rad] -> [N/len, N/rad; N, N len/rad] (as `pmloci stiffness`)
                const double f = a < 3 && b < 3 ? mpl : (a >= 3 && b >= 3 ? 1.0 / mpl : 1.0);
                k(i, a, b) = ok ? Ki(a, b) * f : std::numeric_limits<double>::quiet_NaN();
              }
          }
        }
        py::dict d;
        d["reachable"] = reachable;
        d["K"] = K;
        const std::string len = g::to_string(u.length);
        d["units"] = "[N/" + len + ", N/rad; N, N " + len + "/rad]";
        d["model_file"] = path;
        return d;
      },
      py::arg("mechanism"), py::arg("poses"), py::arg("units") = py::none(), py::arg("model") = py::none(),
      py::arg("euler") = "standard",
      "6 x 6 Cartesian stiffness K_m = sum_i K_i (stiffness paper, eq. (13)) about C, fixed-frame axes, "
      "twist (dp, dphi) and wrench (force, moment) force first, at every row of an (N, 6) pose array; "
      "model: a five-bar stiffness file (default data/stiffness/five_bar_prototype.json). Units as "
      "`pmloci stiffness`: [N/len, N/rad; N, N len/rad]; NaN where unreachable.");
}

}  // namespace pmloci::python
