# pmloci::geometry_exact: exact line geometry (CGAL/GMP) and certified predicates (the CAD meshes
# are in mesh/). Its public headers name CGAL::Gmpq (the exact-line API), so CGAL is a PUBLIC
# dependency of this target (pmloci::mesh uses CGAL privately).
add_library(pmloci_geometry_exact STATIC
  exact_line.cpp
  exact_pose.cpp
  line_variety.cpp
  mechanism_singularity.cpp
  type2_predicate.cpp
  exact_shell_section.cpp
  detail/integer_linear_algebra.cpp
  detail/radical_number.cpp
  detail/rational_conversions.cpp)
add_library(pmloci::geometry_exact ALIAS pmloci_geometry_exact)
target_link_libraries(pmloci_geometry_exact
  PUBLIC pmloci::geometry CGAL::CGAL
  PRIVATE pmloci_warnings)
pmloci_install_module(pmloci_geometry_exact geometry_exact)
