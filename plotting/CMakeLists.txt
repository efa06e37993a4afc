# pmloci::plotting: figures (gnuplot scripts + data, rendered to SVG and PNG). Depends on
# pmloci::loci only.
add_library(pmloci_plotting STATIC gnuplot.cpp section_figure.cpp dexterity_figure.cpp)
add_library(pmloci::plotting ALIAS pmloci_plotting)
target_include_directories(pmloci_plotting PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/pmloci>)
target_link_libraries(pmloci_plotting PUBLIC pmloci::loci PRIVATE pmloci_warnings)
