/// \file bind_symbolic.cpp
/// derive(): the exact Type II loci of both actuation cases for a mechanism's geometry
/// (symbolic/type2_derivation.hpp, eqs. (4.5), (4.30)), as coefficient tables of Fractions.
#include <pybind11/stl.h>

#include "convert.hpp"
#include "symbolic/ginac_bridge.hpp"
#include "symbolic/locus_table.hpp"
#include "symbolic/type2_derivation.hpp"

namespace pmloci::python {
namespace sym = pmloci::symbolic;

void bind_symbolic(py::module_& m) {
  m.def(
      "_derive",
      [](const geometry::Mechanism& mech) {
        std::vector<sym::SymbolicLeg> legs = sym::mechanism_legs(mech);
        py::dict out;
        for (auto c : {sym::ActuationCase::case1, sym::ActuationCase::case2}) {
          sym::Polynomial d;
          sym::ContentSplit split;
          loci::LocusTable table;
          {
            py::gil_scoped_release release;
            d = sym::type2_determinant(legs, c);
            split = sym::split_content(d, {sym::Var::x, sym::Var::y, sym::Var::z});
            table = sym::make_locus_table(d, c);
          }
          py::array_t<int> exponents({static_cast<py::ssize_t>(table.terms.size()), py::ssize_t{9}});
          auto e = exponents.mutable_unchecked<2>();
          py::list rationals;
          std::vector<double> values;
          for (std::size_t t = 0; t < table.terms.size(); ++t) {
            for (int k = 0; k < 9; ++k) e(static_cast<py::ssize_t>(t), k) = table.terms[t].exponents[k];
            rationals.append(fraction(table.terms[t].rational));
            values.push_back(table.terms[t].value);
          }
          py::list factors;
          for (const auto& [f, mult] : split.content_factors)
            factors.append(py::make_tuple(sym::to_cas_text(f), mult));
          py::dict cd;
          cd["case"] = static_cast<int>(c);
          cd["variables"] = std::vector<std::string>{"x", "y", "z", "cphi", "sphi", "ctheta", "stheta", "cpsi", "spsi"};
          cd["exponents"] = exponents;
          cd["coefficients"] = rationals;
          cd["values"] = py::array(py::cast(values));
          cd["content_factors"] = factors;
          cd["primitive_irreducible"] = split.primitive_irreducible;
          cd["certificate"] = split.certificate;
          cd["text"] = sym::to_cas_text(d);
          out[("case" + std::to_string(static_cast<int>(c))).c_str()] = cd;
        }
        return out;
      },
      py::arg("mechanism"));
}

}  // namespace pmloci::python
