# ctest script: outputs as a newcomer reads them. CHECK selects one check:
#   plot_reproducible  `pmloci plot` renders the same bytes twice, and the bytes of the tracked
#                      data/figures/workspace_sections.* (figures in the repository are reproducible)
#   units_labels       printed volumes are in the file's units (mm^3, mm*deg^2 for a mm/deg file)
#   sweep_edge         `pmloci sweep` says when its optimum lies on the edge of the grid
#   six_legs           a 6-leg file (one actuated joint per leg) loads; derive and analyze say at
#                      once what they support (exit 2, naming the file and /legs)
# Variables: PMLOCI, DATA (source data/), WORK, CHECK.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(pmloci out_var)
  execute_process(COMMAND "${PMLOCI}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pmloci ${ARGN} failed (${rc}): ${out} ${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected /${regex}/ in:\n${text}")
  endif()
endfunction()
function(expect_no_match text regex what)
  if(text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: unexpected /${regex}/ in:\n${text}")
  endif()
endfunction()

set(fig "${DATA}/mechanisms/figure_b207_r300.json")
set(proto "${DATA}/mechanisms/prototype_table_3_1.json")

if(CHECK STREQUAL "plot_reproducible")
  pmloci(out plot "${fig}" --out "${WORK}/a")
  pmloci(out plot "${fig}" --out "${WORK}/b")
  foreach(ext png svg gp dat)
    set(name "workspace_sections.${ext}")
    file(SHA256 "${WORK}/a/${name}" a)
    file(SHA256 "${WORK}/b/${name}" b)
    file(SHA256 "${DATA}/figures/${name}" tracked)
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "${name}: two renderings differ")
    endif()
    if(NOT a STREQUAL tracked)
      message(FATAL_ERROR "${name}: differs from the tracked data/figures/${name} (re-render it with "
                          "`pmloci plot data/mechanisms/figure_b207_r300.json --out data/figures`)")
    endif()
  endforeach()
  # The dexterity map of the README (Fig. 3.9).
  pmloci(out dexterity "${DATA}/mechanisms/optimum_1_constant_orientation_table_3_2.json" --out "${WORK}/dex")
  file(SHA256 "${WORK}/dex/dexterity.png" a)
  file(SHA256 "${DATA}/figures/dexterity_optimum_1.png" tracked)
  if(NOT a STREQUAL tracked)
    message(FATAL_ERROR "dexterity.png differs from the tracked data/figures/dexterity_optimum_1.png")
  endif()
elseif(CHECK STREQUAL "units_labels")
  pmloci(out workspace "${proto}" --shells --z 300 --out "${WORK}/shells")
  expect_match("${out}" "volume [0-9.e+]+ mm\\^3 \\(error bound [0-9.e+-]+ mm\\^3, z in \\[[0-9.e+-]+, [0-9.e+-]+\\] mm\\)" "workspace --shells")
  pmloci(out workspace "${proto}" --coupled --resolution 9,12 --out "${WORK}/coupled")
  expect_match("${out}" "V2 = [0-9.e+]+ mm\\*deg\\^2, z in \\[[0-9.e+-]+, [0-9.e+-]+\\] mm" "workspace --coupled")
  pmloci(out workspace "${proto}" --resolution 13,9 --out "${WORK}/v1")
  expect_match("${out}" "V1 = [0-9.e+]+ mm\\^3" "workspace")
  pmloci(out plot "${proto}" --figure coupled --resolution 9,12 --out "${WORK}/plot")
  expect_match("${out}" "V2 = [0-9.e+]+ mm\\*deg\\^2" "plot --figure coupled")
  foreach(t IN ITEMS "${out}")
    expect_no_match("${t}" " m rad\\^2| m\\^3" "SI units in a mm/deg output")
  endforeach()
  pmloci(out workspace "${proto}" --shells --z 0.3 --units m,rad --out "${WORK}/shells_m")
  expect_match("${out}" "volume [0-9.e+-]+ m\\^3" "workspace --shells --units m,rad")
elseif(CHECK STREQUAL "sweep_edge")
  # The V1 maximum of this grid is at its upper alpha1 and r nodes (the thesis's optimum (45 deg,
  # 504 mm) is the corner of this range, README).
  set(mech "${DATA}/mechanisms/optimum_1_constant_orientation_table_3_2.json")
  pmloci(out sweep "${mech}" --alpha1 20:45:3 --r 400:504:2 --resolution 19,13 --out "${WORK}/edge.json")
  expect_match("${out}" "on the edge of the grid: [^)]*alpha1 at its upper bound" "sweep, optimum on the edge")
  file(READ "${WORK}/edge.json" j)
  string(JSON edges GET "${j}" best_on_grid_edge)
  expect_match("${edges}" "alpha1 at its upper bound" "sweep JSON best_on_grid_edge")
  # One node per axis: no edge to speak of.
  pmloci(out sweep "${mech}" --alpha1 45:45:1 --r 504:504:1 --resolution 19,13 --out "${WORK}/one.json")
  expect_no_match("${out}" "edge of the grid" "sweep, single design")
elseif(CHECK STREQUAL "six_legs")
  set(six "${WORK}/six_legs.json")
  file(WRITE "${six}" [=[
{"format": "pmloci-mechanism/1", "name": "six legs", "source": "test", "units": {"length": "mm", "angle": "deg"}, "link_diameter": 30, "legs": [
    {"base": [300.000, 0.000, 0], "platform": [140.954, 51.303, 0], "l1": 180, "l2": 180, "l5": 360, "cone_axis": [0, 0, -1], "cone_half_angle": 35, "actuated": ["theta2"]},
    {"base": [150.000, 259.808, 0], "platform": [26.047, 147.721, 0], "l1": 180, "l2": 180, "l5": 360, "cone_axis": [0, 0, -1], "cone_half_angle": 35, "actuated": ["theta2"]},
    {"base": [-150.000, 259.808, 0], "platform": [-114.907, 96.418, 0], "l1": 180, "l2": 180, "l5": 360, "cone_axis": [0, 0, -1], "cone_half_angle": 35, "actuated": ["theta2"]},
    {"base": [-300.000, 0.000, 0], "platform": [-140.954, -51.303, 0], "l1": 180, "l2": 180, "l5": 360, "cone_axis": [0, 0, -1], "cone_half_angle": 35, "actuated": ["theta2"]},
    {"base": [-150.000, -259.808, 0], "platform": [-26.047, -147.721, 0], "l1": 180, "l2": 180, "l5": 360, "cone_axis": [0, 0, -1], "cone_half_angle": 35, "actuated": ["theta2"]},
    {"base": [150.000, -259.808, 0], "platform": [114.907, -96.418, 0], "l1": 180, "l2": 180, "l5": 360, "cone_axis": [0, 0, -1], "cone_half_angle": 35, "actuated": ["theta2"]}]}
]=])
  pmloci(out ik "${six}" --pose 0,0,300,0,0,0)
  foreach(cmd derive analyze)
    execute_process(COMMAND "${PMLOCI}" ${cmd} "${six}" --out "${WORK}/${cmd}_out"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 2)
      message(FATAL_ERROR "${cmd} on a 6-leg file: expected exit code 2, got ${rc}: ${out} ${err}")
    endif()
    expect_match("${err}" "six_legs.json: /legs: 6 legs, 6 of them actuated \\(6 actuated joints\\).*exactly 3 legs" "${cmd}")
    expect_no_match("${err}" "Type2Surface" "${cmd}")
    if(EXISTS "${WORK}/${cmd}_out")
      message(FATAL_ERROR "${cmd} on a 6-leg file left ${WORK}/${cmd}_out")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "unknown CHECK=${CHECK}")
endif()
file(REMOVE_RECURSE "${WORK}")
