# pmloci::plotting: figures (gnuplot scripts + data, rendered to SVG and PNG). Depends on
# pmloci::loci only.
add_library(pmloci_plotting STATIC gnuplot.cpp section_figure.cpp dexterity_figure.cpp
  locus_scene.cpp surface3d_figure.cpp scene_sections_figure.cpp top_view_figure.cpp
  conic_map_figure.cpp surface_figure.cpp stiffness_figure.cpp
  coupled_workspace_figure.cpp)
add_library(pmloci::plotting ALIAS pmloci_plotting)
target_include_directories(pmloci_plotting PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pmloci>)
target_link_libraries(pmloci_plotting PUBLIC pmloci::loci pmloci::stiffness PRIVATE pmloci_warnings)
pmloci_install_module(pmloci_plotting plotting)
