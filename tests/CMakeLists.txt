# Tests. Labels:  unit         fast, no MPI launch (seconds in all)
#                 integration  runs the built liggghts / OpenFOAM apps under mpirun
#                 errors       (also integration) bad input gets a message that names it
# Fast loop:  ctest --test-dir build -L unit
find_package(GTest REQUIRED)
include(GoogleTest)

# ---- validation/: the pipeline on synthetic input (numpy from Debian) --------
set(DEBIAN_PYTHON /usr/bin/python3)
set(VALIDATION_DIR ${PROJECT_SOURCE_DIR}/validation)
file(GLOB _validation_tests RELATIVE ${VALIDATION_DIR}/tests ${VALIDATION_DIR}/tests/test_*.py)
foreach(_t ${_validation_tests})
  string(REPLACE ".py" "" _module ${_t})
  add_test(NAME validation_${_module}
    COMMAND ${DEBIAN_PYTHON} -m unittest -v tests.${_module}
    WORKING_DIRECTORY ${VALIDATION_DIR})
  set_tests_properties(validation_${_module} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()

if(NOT TARGET liggghts_bin)
  return()   # the rest tests the LIGGGHTS and OpenFOAM sides
endif()

add_executable(test_fix_cpm_options unit/test_fix_cpm_options.cpp)
target_link_libraries(test_fix_cpm_options PRIVATE cpm_fix_options GTest::gtest_main)
target_compile_definitions(test_fix_cpm_options PRIVATE FIX_CPM_DOC="${PROJECT_SOURCE_DIR}/liggghts-fix-cpm/doc/fix_cpm.txt")
gtest_discover_tests(test_fix_cpm_options PROPERTIES LABELS unit)
add_executable(test_fix_cpm_adaptor unit/test_fix_cpm_adaptor.cpp)
cfdcpm_vtk_targets(CommonCore CommonDataModel IOLegacy)
target_link_libraries(test_fix_cpm_adaptor PRIVATE cpm_fix_options GTest::gtest_main VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy)
gtest_discover_tests(test_fix_cpm_adaptor PROPERTIES LABELS unit)

set(CHECK_RUN "${CMAKE_CURRENT_SOURCE_DIR}/integration/check-run.sh")
set(TEST_WORK "${CMAKE_CURRENT_BINARY_DIR}/work")
set(CPM_BOX_TEMPLATE "${CMAKE_CURRENT_SOURCE_DIR}/inputs/in.cpm_box.template")
set(LIGGGHTS_EXE $<TARGET_FILE:liggghts_bin>)

# cpm_box_test(NAME LABELS NP <check-run options>...): the box template with fix cpm.
function(cpm_box_test name labels np)
  add_test(NAME ${name}
    COMMAND bash ${CHECK_RUN} --np ${np} --workdir ${TEST_WORK}/${name} --template ${CPM_BOX_TEMPLATE}
            --set BOUNDARY=f\ f\ f --set GROUP=all --set FILL_HEIGHT=0.008 --set DIAMETER=0.001 --set RUN_STEPS=0
            ${ARGN} -- ${LIGGGHTS_EXE} -echo screen -in in.test)
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 120 PROCESSORS ${np})
endfunction()

# ---- LIGGGHTS with fix cpm ------------------------------------------------
add_test(NAME liggghts_help_lists_fix_cpm
  COMMAND bash -c "'${LIGGGHTS_EXE}' -h | sed -n '/^. Fix styles/,/^. Compute styles/p' | grep -qw cpm")
set_tests_properties(liggghts_help_lists_fix_cpm PROPERTIES LABELS integration)

foreach(np 1 2)
  cpm_box_test(liggghts_fix_cpm_run0_np${np} integration ${np}
    --set FIX_CPM_ARGS=cells\ 4\ 4\ 8
    --expect "Loop time of" --reject "ERROR")
endforeach()

foreach(np 1 2)
  cpm_box_test(liggghts_fix_cpm_run10_np${np} integration ${np}
    --set FIX_CPM_ARGS=cells\ 4\ 4\ 8 --set RUN_STEPS=10 --set EXTRA_AFTER=fix\ g\ all\ gravity\ 9.81\ vector\ 0\ 0\ -1
    --expect "Loop time of" --reject "ERROR")
endforeach()

# ---- fix cpm physics without gas (issue 4) ---------------------------------
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(CHECK_CPM "${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_cpm_run.py")
set(INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/inputs)

# MPI (docs/parallel.md): the cell fields after 10 steps on 2, 3 and 4 ranks
# (4 oversubscribed here), split in z, in y, in both, in x down to one cell
# layer per rank, are those of 1 rank to 1e-12 ...
set(AGREEMENT bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/decomposition-agreement.sh ${LIGGGHTS_EXE} ${INPUTS}/in.mpi_bed)
add_test(NAME liggghts_fix_cpm_mpi_cell_sums
  COMMAND ${AGREEMENT} ${TEST_WORK}/mpi_cell_sums 10 1e-12 2:1x1x2 2:1x2x1 3:1x1x3 4:1x2x2 4:2x2x1 4:4x1x1)
# ... with ranks that hold no atom (the bed fills 0.008 m of the 0.02 m) ...
add_test(NAME liggghts_fix_cpm_mpi_empty_ranks
  COMMAND ${AGREEMENT} ${TEST_WORK}/mpi_empty_ranks 10 1e-12 4:1x1x4 4:2x1x2 -- -var zfill 0.008)
# ... with atoms two cells outside their sub-domains (fast, exchanged every
# 100 steps only): the windows grow, the fields stay those of 1 rank (the
# tolerance allows for the growth of round-off over 20 fast steps) ...
add_test(NAME liggghts_fix_cpm_mpi_stray_atoms
  COMMAND ${AGREEMENT} ${TEST_WORK}/mpi_stray_atoms 20 1e-9 2:2x1x1 4:2x2x1 -- -var every 100 -var speed 2)
set_tests_properties(liggghts_fix_cpm_mpi_stray_atoms PROPERTIES
  ENVIRONMENT "EXPECT=the halo follows")
set_tests_properties(liggghts_fix_cpm_mpi_empty_ranks liggghts_fix_cpm_mpi_stray_atoms PROPERTIES
  LABELS integration PROCESSORS 2 TIMEOUT 300)
# ... with the wall-layer gradient (issue 22), whose centre-of-mass offset
# cancels digits: to round-off (1e-11; measured 1.8e-12) ...
add_test(NAME liggghts_fix_cpm_mpi_wall_gradient
  COMMAND ${AGREEMENT} ${TEST_WORK}/mpi_wall_gradient 10 1e-11 2:1x1x2 2:2x1x1 4:2x2x1 -- -var wall_gradient moment)
set_tests_properties(liggghts_fix_cpm_mpi_wall_gradient PROPERTIES LABELS integration PROCESSORS 2 TIMEOUT 300)
# ... with the intra-cell collisions of docs/model.md section 7d (issue 27):
# the decay factors and the collisional stress come from the summed sums, so
# any decomposition gives 1 rank's cell fields to round-off ...
add_test(NAME liggghts_fix_cpm_mpi_dissipation
  COMMAND ${AGREEMENT} ${TEST_WORK}/mpi_dissipation 10 1e-11 2:1x1x2 2:2x1x1 4:2x2x1 --
          -var dissipation collisional -var dissipation_stress kinetic)
set_tests_properties(liggghts_fix_cpm_mpi_dissipation PROPERTIES LABELS integration PROCESSORS 2 TIMEOUT 300)
# ... and the global statistics within sampling noise after 1000 steps.
add_test(NAME liggghts_fix_cpm_mpi_statistics
  COMMAND bash -c "bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/mpi-agreement.sh ${LIGGGHTS_EXE} ${INPUTS}/in.mpi_bed \
                   ${TEST_WORK}/mpi_statistics 1000 0 -- thermo np1/log.liggghts np2/log.liggghts --column zcm --from 500 --rtol 2e-3 \
                   && cd ${TEST_WORK}/mpi_statistics && python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/compare_runs.py \
                   thermo np1/log.liggghts np2/log.liggghts --column cpm[2] --from 500 --rtol 0.25 --sigmas 3")
set_tests_properties(liggghts_fix_cpm_mpi_cell_sums liggghts_fix_cpm_mpi_statistics PROPERTIES
  LABELS integration PROCESSORS 2 TIMEOUT 300)

# A dry run continued from LIGGGHTS' restart file is the run that never
# stopped, bit for bit, through the floor impact (issue 12, point 1; with
# LIGGGHTS' atom sort off, docs/fix_cpm.md "Restart").
add_test(NAME liggghts_fix_cpm_restart_bit_identical
  COMMAND bash -c "rm -rf '${TEST_WORK}/restart' && mkdir -p '${TEST_WORK}/restart' && cd '${TEST_WORK}/restart' \
                   && for part in whole first second; do '${LIGGGHTS_EXE}' -in '${INPUTS}/in.restart' -var part $part \
                        -echo none -log log.$part > screen.$part 2>&1 || { tail -n 30 screen.$part; exit 1; }; done \
                   && test -s whole.dump && cmp whole.dump second.dump && echo 'restart: bit-identical'")
set_tests_properties(liggghts_fix_cpm_restart_bit_identical PROPERTIES LABELS integration TIMEOUT 300)

# Free fall of a dilute cloud: no spurious force where SS has none.
function(cpm_run_test name)
  cmake_parse_arguments(T "" "INPUT" "VARS;CHECK" ${ARGN})
  set(_vars)
  foreach(kv IN LISTS T_VARS)
    string(REPLACE "=" ";" _kv "${kv}")
    list(APPEND _vars -var ${_kv})
  endforeach()
  string(JOIN " " _vars ${_vars})
  add_test(NAME ${name}
    COMMAND bash -c "rm -rf '${TEST_WORK}/${name}' && mkdir -p '${TEST_WORK}/${name}' && cd '${TEST_WORK}/${name}' \
                     && '${LIGGGHTS_EXE}' -in '${T_INPUT}' -echo none ${_vars} > screen.txt 2>&1 \
                     || { tail -n 30 screen.txt; exit 1; }; ${T_CHECK}")
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 600)
endfunction()
cpm_run_test(liggghts_fix_cpm_freefall_ss INPUT ${INPUTS}/in.freefall VARS stress=ss
  CHECK "${CHECK_CPM} freefall log.liggghts --dt 0.0002 --g -9.81 --rtol 1e-9")
# HC has a pressure at every eps_s and its correction is not momentum
# conserving: the drift from g is reported, not bounded.
cpm_run_test(liggghts_fix_cpm_freefall_hc_report INPUT ${INPUTS}/in.freefall VARS stress=hc
  CHECK "${CHECK_CPM} freefall log.liggghts --dt 0.0002 --g -9.81 --report-only")

# Pour and settle 6192 particles (issue 4, 5a), then stay at rest (5b), with
# the default options at dt = 1e-4. After a 2 s pour, the bed has settled
# when its mean height changes by less than 10 um in each of two successive
# 0.5 s (5-7.5 s after the release, depending on round-off); from then on,
# for one second, the mean particle speed must stay below 1e-3 m/s at every
# output step (0.69-0.80e-3 in the runs of docs/fix_cpm.md) and the mean
# displacement below 1 mm.
cpm_run_test(liggghts_fix_cpm_pour_settle INPUT ${INPUTS}/in.pour VARS stress=ss pour=20000 rest=10000
  CHECK "${CHECK_CPM} pour log.liggghts cells_{settled}.vtk --eps-max 0.64 \
         && ${CHECK_CPM} rest log.liggghts --column vmean --from settled --below 1e-3 \
         && ${CHECK_CPM} rest log.liggghts --column dmean --from settled --below 1e-3")
# the longest test: start it first so that the others run beside it
set_tests_properties(liggghts_fix_cpm_pour_settle PROPERTIES COST 1000)

# ---- bad input: each error names the problem ------------------------------
function(cpm_error_test name expected)
  cpm_box_test(liggghts_fix_cpm_error_${name} "integration;errors" 1 ${ARGN} --fail --expect "${expected}")
endfunction()
cpm_error_test(unknown_keyword "ERROR: fix cpm: unknown keyword 'foo'"
  --set FIX_CPM_ARGS=cells\ 4\ 4\ 8\ foo\ 1)
cpm_error_test(missing_cells "ERROR: fix cpm: missing required keyword 'cells nx ny nz'"
  --set FIX_CPM_ARGS=stress\ ss)
cpm_error_test(bad_stress_model "unknown stress model 'dem' (valid: ss, hc, lun)"
  --set FIX_CPM_ARGS=cells\ 4\ 4\ 8\ stress\ dem)
cpm_error_test(bad_number "keyword 'eps_max' expects a number for eps_max, got 'high'"
  --set FIX_CPM_ARGS=cells\ 4\ 4\ 8\ eps_max\ high)
cpm_error_test(zero_cells "keyword 'cells': ny must be a positive cell count, got 0"
  --set FIX_CPM_ARGS=cells\ 4\ 0\ 8)
cpm_error_test(grid_not_covering_box "fix cpm: grid bounds z [0, 0.01] do not cover the simulation box z [0, 0.02]"
  --set FIX_CPM_ARGS=cells\ 4\ 4\ 8\ bounds\ 0\ 0.01\ 0\ 0.01\ 0\ 0.01)
cpm_error_test(periodic_box "fix cpm: the box is periodic in x"
  --set BOUNDARY=p\ f\ f --set FIX_CPM_ARGS=cells\ 4\ 4\ 8)
cpm_error_test(particle_larger_than_cell "fix cpm: particle diameter 0.004 is larger than the smallest cell size 0.0025"
  --set DIAMETER=0.004 --set FILL_HEIGHT=0.002 --set FIX_CPM_ARGS=cells\ 4\ 4\ 8)
cpm_error_test(with_nve_sphere "fix cpm integrates the particles itself: fix nve (nve/sphere) acts on the same atoms"
  --set FIX_CPM_ARGS=cells\ 4\ 4\ 8 --set EXTRA_AFTER=fix\ nve\ all\ nve/sphere)
cpm_error_test(group_not_all "fix cpm: must act on group 'all'"
  --set EXTRA_BEFORE=group\ low\ id\ <=\ 10 --set GROUP=low --set FIX_CPM_ARGS=cells\ 4\ 4\ 8
  --set RUN_STEPS=0)
# `gas coupled` makes the coupling's per-atom arrays itself (the compute
# reads one; without it: "Could not find compute reduce fix ID") ...
cpm_box_test(liggghts_fix_cpm_coupled_makes_its_arrays integration 1
  --set FIX_CPM_ARGS=cells\ 4\ 4\ 8\ gas\ coupled --set RUN_STEPS=10
  --set EXTRA_AFTER=compute\ drag\ all\ reduce\ sum\ f_Ksl\ f_uf[3]\ f_dragforce[3]
  --expect "Loop time of" --reject "ERROR")
# ... and a script that declares one after the fix still runs
cpm_box_test(liggghts_fix_cpm_coupled_declared_arrays integration 1
  --set FIX_CPM_ARGS=cells\ 4\ 4\ 8\ gas\ coupled --set RUN_STEPS=10
  --set EXTRA_AFTER=fix\ Ksl\ all\ property/atom\ Ksl\ scalar\ yes\ no\ no\ 0
  --expect "Loop time of" --reject "ERROR")
# an infinite force on every atom (the walls put them back at x = xhi - r, with
# infinite velocities): the run stops at the first step, before the collision
# update uses the non-finite cell statistics
cpm_error_test(non_finite_force "fix cpm: non-finite cell statistics in 16 cell(s), the first is cell 3, at step 1"
  --set FIX_CPM_ARGS=cells\ 4\ 4\ 8 --set EXTRA_BEFORE=variable\ fx\ atom\ 1e308*1e308
  --set EXTRA_AFTER=fix\ bad\ all\ addforce\ v_fx\ 0\ 0 --set RUN_STEPS=5)

# docs/model.md section 7d: homogeneous cooling of fix cpm's collisional
# dissipation (the default reference, the measured friction law) against the
# committed DEM runs (validation/reference/cooling) within 20% in KE(0)/KE(0.5 s),
# at eps_s 0.2 and 0.35, mu 0 and 0.35 (eps_s 0.5 misses: docs/model.md);
# the paper's scheme keeps nearly all its energy, and must fail the same check
set(_cwork ${TEST_WORK}/cooling)
add_test(NAME liggghts_fix_cpm_cooling_against_dem
  COMMAND bash -c "rm -rf ${_cwork} && mkdir -p ${_cwork} && export CFDCPM_LIGGGHTS=$<TARGET_FILE:liggghts_bin> \
    && ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/validation/cooling.py run ${_cwork} --mode cpm --eps 0.2 0.35 --label cpm \
         --cpm 'dissipation collisional' \
    && ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/validation/cooling.py run ${_cwork} --mode cpm --eps 0.35 --mu 0.35 --label paper \
    && ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/validation/cooling.py report ${_cwork} --reference ${PROJECT_SOURCE_DIR}/validation/reference/cooling \
         --check cpm --check-eps 0.2 0.35 \
    && ! ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/validation/cooling.py report ${_cwork} --reference ${PROJECT_SOURCE_DIR}/validation/reference/cooling \
         --check paper > /dev/null")
set_tests_properties(liggghts_fix_cpm_cooling_against_dem PROPERTIES LABELS integration TIMEOUT 600 PROCESSORS 2)

# issue 27's bed instruments start: validation/bubble.py's mesh, split at its
# two jets (6 jet faces), runs in CPM mode with every particle kept, and
# validation/dem-stress-run.sh's contact virials are reduced by
# validation/constitutive.py
set(_bwork ${TEST_WORK}/bubble_setup)
add_test(NAME validation_bubble_and_stress_instruments_start
  COMMAND bash -c "rm -rf ${_bwork} && mkdir -p ${_bwork} && export CFDCPM_BUILD_DIR=${PROJECT_BINARY_DIR} \
    && CFDCPM_BUBBLE_END=0.002 ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/validation/bubble.py run ${_bwork}/bubble --case pair --mode cpm --jobs 1 \
    && grep -A3 '^ *jet' ${_bwork}/bubble/cpm-pair/run/CFD/constant/polyMesh/boundary | grep -q 'nFaces *6;' \
    && grep -q 'particles 24750 (lost 0' ${_bwork}/bubble/cpm-pair/run/CFD/log.cpmFoam \
    && bash ${PROJECT_SOURCE_DIR}/validation/dem-stress-run.sh ${_bwork}/stress 0.0004 \
    && ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/validation/constitutive.py ${_bwork}/stress/run/CFD/post --window 0 1 --out ${_bwork}/stress \
    && test -s ${_bwork}/stress/constitutive.json")
set_tests_properties(validation_bubble_and_stress_instruments_start PROPERTIES LABELS integration TIMEOUT 600)

# (issue 13) the set-up's packages and Debian's paraview, python3-paraview and
# liggghts stay installed together (apt-get -s), and the build uses no file
# of libvtk9-dev (docs/build.md, "ParaView")
add_test(NAME setup_coexists_with_paraview
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/coexists-with-paraview.sh ${PROJECT_BINARY_DIR})
set_tests_properties(setup_coexists_with_paraview PROPERTIES LABELS "integration;setup" TIMEOUT 120 SKIP_RETURN_CODE 77)

# every file of the test cases and of cases/common is in git, not hidden by
# .gitignore (a clean checkout, as CI's, has only those)
add_test(NAME setup_case_files_tracked
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/case-files-tracked.sh)
set_tests_properties(setup_case_files_tracked PROPERTIES LABELS "integration;setup" TIMEOUT 30 SKIP_RETURN_CODE 77)

# ---- OpenFOAM application with LIGGGHTS in-process ------------------------
if(TARGET cpmCouplingCheck)
  set(SMOKE_CASE "${PROJECT_SOURCE_DIR}/cases/smoke")
  foreach(np 1 2)
    set(_pre --pre "blockMesh > log.blockMesh 2>&1")
    set(_par)
    if(np GREATER 1)
      list(APPEND _pre --pre "decomposePar -force > log.decomposePar 2>&1")
      set(_par -parallel)
    endif()
    add_test(NAME openfoam_coupling_check_np${np}
      COMMAND bash ${CHECK_RUN} --np ${np} --workdir ${TEST_WORK}/openfoam_coupling_check_np${np}
              --copy ${SMOKE_CASE}/CFD --copy ${SMOKE_CASE}/DEM --cwd CFD ${_pre}
              --expect "cpmCouplingCheck: mesh cells 128, particles 100, ranks ${np}" --expect "End"
              -- $<TARGET_FILE:cpmCouplingCheck> ${_par})
    set_tests_properties(openfoam_coupling_check_np${np} PROPERTIES LABELS integration TIMEOUT 120 PROCESSORS ${np})
    # the fast uniform-grid locate agrees with OpenFOAM's findCell
    add_test(NAME openfoam_locate_check_np${np}
      COMMAND bash ${CHECK_RUN} --np ${np} --workdir ${TEST_WORK}/openfoam_locate_check_np${np}
              --copy ${SMOKE_CASE}/CFD --cwd CFD ${_pre}
              --expect " 0 differ" --expect "End"
              -- $<TARGET_FILE:cpmCouplingCheck> -checkLocate 5000 ${_par})
    set_tests_properties(openfoam_locate_check_np${np} PROPERTIES LABELS integration TIMEOUT 120 PROCESSORS ${np})
    # cpmFoam's extrapolatedPressurePatches: exact grad p of a linear p next to
    # a zero-gradient inlet (Gauss linear alone gives half its normal part: 3.5 of 7)
    add_test(NAME openfoam_inlet_gradient_check_np${np}
      COMMAND bash ${CHECK_RUN} --np ${np} --workdir ${TEST_WORK}/openfoam_inlet_gradient_check_np${np}
              --copy ${SMOKE_CASE}/CFD --cwd CFD ${_pre}
              --expect "Gauss linear off by up to 3.5," --expect "End"
              -- $<TARGET_FILE:cpmCouplingCheck> -checkGradient inlet ${_par})
    set_tests_properties(openfoam_inlet_gradient_check_np${np} PROPERTIES LABELS integration TIMEOUT 120 PROCESSORS ${np})
    # (issue 29) the general path on an O-grid cylinder: random particles anywhere
    # in its bounding box (a quarter outside the curved wall), mapped by CFDEM's
    # divided model to the cells of whichever rank (volume exact) and given the
    # gas of the cell OpenFOAM's findCell names
    set(_cyl "${PROJECT_SOURCE_DIR}/cases/tests/packedBedCylinder/CFD")
    add_test(NAME openfoam_poly_mapping_check_np${np}
      COMMAND bash ${CHECK_RUN} --np ${np} --workdir ${TEST_WORK}/openfoam_poly_mapping_check_np${np}
              --copy ${_cyl}/system --copy ${_cyl}/constant --pre "mkdir -p 0 && cp ${PROJECT_SOURCE_DIR}/cases/common/fvS* system/" ${_pre}
              --expect "mapped volume off by" --expect " 0 given another cell's gas than findCell's" --expect "End"
              -- $<TARGET_FILE:cpmCouplingCheck> -checkPolyMapping 4000 ${_par})
    set_tests_properties(openfoam_poly_mapping_check_np${np} PROPERTIES LABELS integration TIMEOUT 120 PROCESSORS ${np})
    # (issue 13) CFDEM's viscForce: div tau of a quadratic U is exact (sign and size)
    add_test(NAME openfoam_visc_force_check_np${np}
      COMMAND bash ${CHECK_RUN} --np ${np} --workdir ${TEST_WORK}/openfoam_visc_force_check_np${np}
              --copy ${SMOKE_CASE}/CFD --cwd CFD --pre "cp ${PROJECT_SOURCE_DIR}/cases/common/fvSchemes system/" ${_pre}
              --expect "off by up to" --expect "End"
              -- $<TARGET_FILE:cpmCouplingCheck> -checkViscousForce ${_par})
    set_tests_properties(openfoam_visc_force_check_np${np} PROPERTIES LABELS integration TIMEOUT 120 PROCESSORS ${np})
  endforeach()
endif()

# (issue 29) fix cpm on an OpenFOAM O-grid (keyword 'mesh'; blockMesh makes
# it): a dry bed settles in the cylinder, held by its primitive walls, at
# the packing of eps_max from its height
if(TARGET cpmCouplingCheck)
  add_test(NAME liggghts_fix_cpm_cylinder_mesh_settle
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/cylinder-cpm.sh ${LIGGGHTS_EXE} ${TEST_WORK}/cylinder_mesh_settle)
  set_tests_properties(liggghts_fix_cpm_cylinder_mesh_settle PROPERTIES LABELS integration TIMEOUT 300)
  # ... and with the mesh's own wall patch as an STL side wall (surfaceMeshExtract; fix cpm's
  # surface stl, its triangles in buckets): the same bed settles, no centre past the facets
  add_test(NAME liggghts_fix_cpm_cylinder_mesh_settle_stl
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/cylinder-cpm.sh ${LIGGGHTS_EXE} ${TEST_WORK}/cylinder_mesh_settle_stl --stl)
  set_tests_properties(liggghts_fix_cpm_cylinder_mesh_settle_stl PROPERTIES LABELS integration TIMEOUT 300)
  # the general path on the uniform grid's own cells (read as an OpenFOAM
  # mesh) is the fast path to round-off: 200 steps of a dense agitated bed,
  # every thermo row (max packing, mean Theta, limited corrections, wall
  # impacts, centre of mass, mean speed) to 1e-8 (1e-10 measured)
  add_test(NAME liggghts_fix_cpm_mesh_equals_grid
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/mesh-equals-grid.sh ${LIGGGHTS_EXE} ${TEST_WORK}/mesh_equals_grid)
  set_tests_properties(liggghts_fix_cpm_mesh_equals_grid PROPERTIES LABELS integration TIMEOUT 120)
  # bad input on a mesh: each stops with its message, in the piped log too
  function(cpm_mesh_error_test name np expected)
    string(JOIN " " _vars ${ARGN})
    add_test(NAME liggghts_fix_cpm_error_${name}
      COMMAND bash ${CHECK_RUN} --np 0 --workdir ${TEST_WORK}/mesh_error_${name}
              --copy ${PROJECT_SOURCE_DIR}/cases/tests/packedBedCylinder/CFD --pre "cd CFD && blockMesh > log.blockMesh 2>&1"
              --fail --expect "${expected}"
              -- bash -o pipefail -c "mpirun --oversubscribe -np ${np} ${LIGGGHTS_EXE} -in ${INPUTS}/in.cylinder_settle -echo none -var steps 10 ${_vars} 2>&1 | cat")
    set_tests_properties(liggghts_fix_cpm_error_${name} PROPERTIES LABELS "integration;errors" TIMEOUT 120 PROCESSORS ${np})
  endfunction()
  cpm_mesh_error_test(mesh_wall_missing 1 "lies on none of the walls given by 'surface'" -var top 0.07)
  # lattice points in the box's corners, beyond the cylinder's 10 mm
  cpm_mesh_error_test(mesh_atoms_outside 1 "are in no cell of the mesh" -var bed_radius 0.012)
  cpm_mesh_error_test(mesh_folder_missing 1 "ERROR: fix cpm: keyword 'mesh': OpenFOAM mesh file /nonexistent/points does not exist"
    -var mesh /nonexistent)
  cpm_mesh_error_test(mesh_and_cells 1 "keywords 'cells' and 'mesh' both give the cells" -var e1 cells -var e2 4 -var e3 4 -var e4 4)
  cpm_mesh_error_test(mesh_option_not_yet 1 "the implicit packing correction (section 7c) is not available on a general mesh yet"
    -var e1 packing -var e2 implicit)
  cpm_mesh_error_test(mesh_unknown_primitive 1 "unknown primitive 'zcone'" -var side zcone)
  cpm_mesh_error_test(mesh_two_ranks 2 "keyword 'mesh' runs on 1 rank so far")
  cpm_mesh_error_test(mesh_stl_missing 1 "ERROR: fix cpm: keyword 'mesh': STL file CFD/missing.stl cannot be read"
    -var side_kind stl -var side CFD/missing.stl)
endif()

# ---- coupled gas-particle runs: cpmFoam (issue 5) --------------------------
if(TARGET cpmFoam)
  set(RUN_CASE bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/run-coupled-case.sh ${PROJECT_BINARY_DIR}/bin)
  set(CHECK_COUPLED "${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_coupled.py")
  set(TEST_CASES ${PROJECT_SOURCE_DIR}/cases/tests)
  string(JOIN " " _run_case ${RUN_CASE})

  # coupled_test(NAME NP CASE "KEY=VALUE..." CHECK [FIXTURE_SETUP f] [FIXTURE_REQUIRED f])
  function(coupled_test name np case params check)
    cmake_parse_arguments(T "" "SETUP;REQUIRES" "" ${ARGN})
    set(_work ${TEST_WORK}/${name})
    add_test(NAME ${name}
      COMMAND bash -c "${_run_case} ${TEST_CASES}/${case} ${_work} ${np} ${params} && cd ${_work}/CFD && ${check}")
    set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 900 PROCESSORS ${np})
    if(T_SETUP)
      set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${T_SETUP})
    endif()
    if(T_REQUIRES)
      set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${T_REQUIRES})
    endif()
  endfunction()

  # (1) a single particle settling in still gas reaches the terminal velocity
  foreach(mode cpm dem)
    coupled_test(coupled_settling_${mode} 1 settling "mode=${mode}"
      "${CHECK_COUPLED} terminal log.liggghts --d 1e-4 --rho-p 2500 --rtol 0.02")
  endforeach()

  # (4) a particle leaving through the open top is counted and reported; the run goes on
  coupled_test(coupled_particle_leaves 1 settling "mode=dem script=../DEM/in.liggghts_leaving endTime=0.1"
    "grep -q 'particles 0 (lost 1, outside the mesh 0)' log.cpmFoam && grep -q '^End' log.cpmFoam")

  # bad input: cpmFoam stops with a message that names the problem
  function(coupled_error_test name params expected)
    set(_work ${TEST_WORK}/coupled_error_${name})
    add_test(NAME coupled_error_${name}
      COMMAND bash -c "if ${_run_case} ${TEST_CASES}/settling ${_work} 1 endTime=0.002 ${params}; then \
                         echo 'cpmFoam was expected to fail'; exit 1; fi; \
                       grep -F -- \"${expected}\" ${_work}/CFD/log.cpmFoam \
                       || { echo 'missing message: ${expected}'; tail -n 30 ${_work}/CFD/log.cpmFoam; exit 1; }")
    set_tests_properties(coupled_error_${name} PROPERTIES LABELS "integration;errors" TIMEOUT 120)
  endfunction()
  coupled_error_test(grid_not_mesh "edit=DEM/in.liggghts_cpm:s/cells\\ 4\\ 4\\ 40/cells\\ 4\\ 4\\ 20/"
    "the grid of fix cpm (4 x 4 x 20 cells")
  coupled_error_test(unknown_drag "edit=CFD/constant/couplingProperties:s/GidaspowDrag/StokesDrag/"
    "6(BeetstraDrag DiFeliceDrag ErgunDrag GidaspowDrag KochHillDrag WenYuDrag)")
  coupled_error_test(unknown_void_fraction "edit=CFD/constant/couplingProperties:s/trilinear/bilinear/"
    "3(centre divided trilinear)")
  coupled_error_test(bad_model_type "modelType=C" "modelType C is not valid: use A or B")
  coupled_error_test(bad_particle_mode "mode=sph" "particleMode sph is not valid: use cpm or dem")
  coupled_error_test(missing_script "script=../DEM/in.missing" "in.missing\\\" not found")
  coupled_error_test(non_uniform_mesh "edit=CFD/system/blockMeshDict:s/1\\ 1\\ 1\\\\x29/1\\ 1\\ 3\\\\x29/"
    "fix cpm on its uniform grid (fix cpm cells NX NY NZ) needs a uniform Cartesian mesh, and the mesh has")
  # (issue 29) DEM mode on a graded mesh takes the general path, where trilinear has no meaning
  coupled_error_test(trilinear_general_mesh "mode=dem edit=CFD/system/blockMeshDict:s/1\\ 1\\ 1\\\\x29/1\\ 1\\ 3\\\\x29/"
    "voidFractionModel trilinear does not run on the general path of any mesh, which this coupling takes: use centre or divided")
  coupled_error_test(dem_time_step "mode=dem edit=DEM/in.liggghts_dem:s/timestep\\ .*/timestep\\ 0.00003/"
    "is not a whole multiple of the LIGGGHTS time step")

  # (issue 29) DEM mode on any mesh: a fixed bed in an O-grid cylinder (curved,
  # non-orthogonal cells; CFDEM's divided void fraction on them) against Ergun
  # with the bed's mean voidage (8640 beads of 1.14 mm in the mesh's 1.8369e-5 m^3);
  # on 2 ranks by scotch, so LIGGGHTS' sub-domains are not OpenFOAM's
  # ; and 2 ranks map the particles to the same voidfraction as 1, to round-off
  set(_cyl_check "grep -q 'so the coupling takes the general path' log.cpmFoam && grep -q 'outside the mesh 0)' log.cpmFoam && ${CHECK_COUPLED} ergun postProcessing/pressureDrop.dat --U 0.05 --d 1.14e-3 --eps-s 0.36488 --L 0.06 --rtol 0.05 && ${CHECK_COUPLED} continuity log.cpmFoam")
  coupled_test(coupled_packed_bed_cylinder_np1 1 packedBedCylinder "inletVelocity=0.05" "${_cyl_check}" SETUP cylinder_np1)
  coupled_test(coupled_packed_bed_cylinder_np2 2 packedBedCylinder "inletVelocity=0.05 decompose=scotch"
    "${_cyl_check} && WM_PROJECT_DIR=\${WM_PROJECT_DIR:-/usr/share/openfoam} reconstructPar -latestTime > log.reconstructPar 2>&1 \
     && ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/compare_runs.py foam 0.2/voidfraction ${TEST_WORK}/coupled_packed_bed_cylinder_np1/CFD/0.2/voidfraction --rtol 1e-12"
    REQUIRES cylinder_np1)
  # DEM mode fluidised inside an STL wall, the mesh's own wall patch (surfaceMeshExtract): 3,280 beads of
  # 1.14 mm at 1 m/s (about 1.6 U_mf; the 20 mm column slugs with a period near 0.15 s, so 0.1-0.6 s):
  # no particle leaves the wall or the mesh, and the pressure drop is the bed's weight over the 16-gon's
  # 3.0615e-4 m^2 within ErgunTestMPI's 4% (6.3614e-3 kg)
  coupled_test(coupled_fluidized_cylinder_stl_dem 1 packedBedCylinder
    "inletVelocity=1.0 script=../DEM/in.liggghts_stl stl=walls:../DEM/walls.stl endTime=0.6 edit=CFD/system/controlDict:s/^deltaT\\\\x20.*/deltaT\\\\x200.0002\;/"
    "grep -q 'particles 3280 (lost 0, outside the mesh 0)' log.cpmFoam && grep -q 'so the coupling takes the general path' log.cpmFoam \
     && ${CHECK_COUPLED} weight postProcessing/pressureDrop.dat --mass 0.0063614 --area 3.0615e-4 --from 0.1 --rtol 0.04 --sigmas 2.5 \
     && ${CHECK_COUPLED} continuity log.cpmFoam")
  # ... and the same beads in CPM mode, fix cpm on the O-grid itself (its keyword 'mesh', walls as
  # primitives; issue 29), one CPM step per fluid step of 2e-4 s: none leaves, and the pressure drop
  # is the bed's weight within the same 4% (+2.2% measured; DEM +0.4%)
  coupled_test(coupled_fluidized_cylinder_cpm 1 packedBedCylinder
    "inletVelocity=1.0 script=../DEM/in.liggghts_cpm mode=cpm endTime=0.6 edit=CFD/system/controlDict:s/^deltaT\\\\x20.*/deltaT\\\\x200.0002\;/"
    "grep -q 'particles 3280 (lost 0, outside the mesh 0)' log.cpmFoam && grep -q 'fix cpm runs on the mesh itself' log.cpmFoam \
     && ${CHECK_COUPLED} weight postProcessing/pressureDrop.dat --mass 0.0063614 --area 3.0615e-4 --from 0.1 --rtol 0.04 --sigmas 2.5 \
     && ${CHECK_COUPLED} continuity log.cpmFoam")
  # ... and with ErgunTestMPI's kind of wall, a zcylinder primitive of the arcs' radius (the
  # facets lie 0.19 mm inside it, less than a bead's radius): the wall check passes it (cell
  # centres on both sides of the axis are not on two sides of the wall) and the beads stay in
  coupled_test(coupled_fluidized_cylinder_primitive_dem 1 packedBedCylinder
    "inletVelocity=1.0 script=../DEM/in.liggghts_stl stl=walls:../DEM/walls.stl endTime=0.02 edit=CFD/system/controlDict:s/^deltaT\\\\x20.*/deltaT\\\\x200.0002\;/ edit=DEM/in.liggghts_stl:s/mesh\\\\x20n_meshes\\\\x201\\\\x20meshes\\\\x20wallMesh/primitive\\\\x20type\\\\x201\\\\x20zcylinder\\\\x200.01\\\\x200\\\\x200/"
    "grep -q 'particles 3280 (lost 0, outside the mesh 0)' log.cpmFoam && ! grep -q 'cuts through the mesh' log.cpmFoam")
  # a graded block (cells 3 times longer at the top) takes the general path too: Ergun as on the uniform box
  coupled_test(coupled_packed_bed_graded 1 packedBed
    "inletVelocity=0.05 edit=CFD/system/blockMeshDict:s/1\\ 1\\ 1\\\\x29/1\\ 1\\ 3\\\\x29/ edit=CFD/constant/couplingProperties:s/trilinear/divided/"
    "grep -q 'so the coupling takes the general path' log.cpmFoam && ${CHECK_COUPLED} ergun postProcessing/pressureDrop.dat --U 0.05 --d 1.14e-3 --eps-s 0.397177 --L 0.1 --rtol 0.05")
  # a particle script without the mesh's curved wall: the particles beyond it are counted and said, the run goes on
  coupled_test(coupled_poly_particles_outside_mesh 1 packedBedCylinder
    "inletVelocity=0.05 endTime=0.01 edit=DEM/in.liggghts_fixed:s/cylinder\\ z\\ 0\\ 0\\ 0.0094/cylinder\\ z\\ 0\\ 0\\ 0.0100/"
    "grep -q 'particle(s) are in no cell of the mesh at t = 0.001 s: they are inside LIGGGHTS' log.cpmFoam && grep -q 'outside the mesh 384)' log.cpmFoam")

  # (2) fixed packed bed: pressure drop vs Ergun at three flow rates
  set(_ergun "--d 1.14e-3 --eps-s 0.397177 --L 0.1 --rtol 0.05")
  foreach(U 0.02 0.05 0.1)
    coupled_test(coupled_packed_bed_U${U} 1 packedBed "inletVelocity=${U}"
      "${CHECK_COUPLED} ergun postProcessing/pressureDrop.dat --U ${U} ${_ergun} && ${CHECK_COUPLED} continuity log.cpmFoam"
      SETUP packed_bed_U${U})
  endforeach()
  # (issue 29) the general path on the uniform box (meshPath general): CFDEM's divided void
  # fraction maps the same volumes into the same cells as the fast path's, to round-off; the
  # gas at a particle is its cell's (the fast path interpolates), so the pressure drop agrees to 1%
  coupled_test(coupled_packed_bed_divided 1 packedBed "inletVelocity=0.05 edit=CFD/constant/couplingProperties:s/trilinear/divided/"
    "${CHECK_COUPLED} ergun postProcessing/pressureDrop.dat --U 0.05 ${_ergun}" SETUP packed_bed_divided)
  coupled_test(coupled_packed_bed_general_path 1 packedBed
    "inletVelocity=0.05 edit=CFD/constant/couplingProperties:s/trilinear\\\\x3b/divided\\\\x3b\\ meshPath\\ general\\\\x3b/"
    "grep -q 'meshPath general asks for the general path, so the coupling takes the general path' log.cpmFoam \
     && ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/compare_runs.py foam 0.2/voidfraction ${TEST_WORK}/coupled_packed_bed_divided/CFD/0.2/voidfraction --rtol 1e-12 \
     && ${CHECK_COUPLED} compare postProcessing/pressureDrop.dat ${TEST_WORK}/coupled_packed_bed_divided/CFD/postProcessing/pressureDrop.dat --rtol 0.01"
    REQUIRES packed_bed_divided)
  # ... and on a bed whose voidfraction is not uniform (the coarse bed's lattice of 2.2 mm in 5 mm
  # cells, DEM mode), after the first coupling step: the same voidfraction, p, U (to 1e-12; later
  # steps part, as CFDEM's divided puts sub-points on the cell faces of this lattice)
  set(_first_step "mode=dem endTime=0.0002 edit=CFD/system/controlDict:s/^writeInterval\\ .*/writeInterval\\ 1\\\\x3b/")
  coupled_test(coupled_coarse_bed_divided_step 1 fluidizedBedCoarse
    "${_first_step} edit=CFD/constant/couplingProperties:s/trilinear/divided/" "test -f 0.0002/voidfraction" SETUP coarse_divided_step)
  coupled_test(coupled_coarse_bed_general_path_step 1 fluidizedBedCoarse
    "${_first_step} edit=CFD/constant/couplingProperties:s/trilinear\\\\x3b/divided\\\\x3b\\ meshPath\\ general\\\\x3b/"
    "grep -q 'so the coupling takes the general path' log.cpmFoam && for f in voidfraction p U$<SEMICOLON> do ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/compare_runs.py foam 0.0002/$f ${TEST_WORK}/coupled_coarse_bed_divided_step/CFD/0.0002/$f --rtol 1e-12 || exit 1$<SEMICOLON> done"
    REQUIRES coarse_divided_step)
  # (5) the same on two ranks (decomposePar + LIGGGHTS processors)
  coupled_test(coupled_packed_bed_np2 2 packedBed "inletVelocity=0.05"
    "${CHECK_COUPLED} ergun postProcessing/pressureDrop.dat --U 0.05 ${_ergun} \
     && ${CHECK_COUPLED} compare postProcessing/pressureDrop.dat ${TEST_WORK}/coupled_packed_bed_U0.05/CFD/postProcessing/pressureDrop.dat --rtol 0.03"
    REQUIRES packed_bed_U0.05)

  # (issue 13) a CFDEM user's couplingProperties and LIGGGHTS run script (the
  # shape of CFDEM's ErgunTestMPI, written from CFDEM's documented syntax;
  # docs/cfdem-keywords.md) run unedited in DEM mode, on a uniform box mesh:
  # the bed's pressure drop is Koch-Hill's, the file's drag (Gidaspow's
  # default reads 16% lower), and the log says how the keywords were read
  # and gradPForce's sum over the bed is V_s dp/L (4000 beads of 1 mm)
  coupled_test(cfdem_ergun_case 1 cfdemErgun ""
    "${CHECK_COUPLED} koch-hill postProcessing/pressureDrop.dat --U 0.01 --d 1e-3 --eps-s 0.5235988 --L 0.04 --rtol 0.05 \
     && ${CHECK_COUPLED} pressure-force postProcessing/pressureDrop.dat log.liggghts --volume 2.0943951e-6 --L 0.04 --rtol 0.05 \
     && grep -q 'locateModel engine: the cell of a particle' log.cpmFoam \
     && grep -q 'dividedProps alphaMin 0.35: minVoidfraction' log.cpmFoam \
     && grep -q '100 particle step(s) of 1e-05 s per fluid step' log.cpmFoam")
  # (issue 23) a CFDEM tutorial's layout and files as written (cases/tests/cfdemTutorial)
  add_test(NAME cfdem_tutorial_case
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/cfdem-tutorial.sh ${PROJECT_BINARY_DIR}/bin ${TEST_WORK}/cfdem_tutorial_case 2)
  set_tests_properties(cfdem_tutorial_case PROPERTIES LABELS integration TIMEOUT 600 PROCESSORS 2)
  # (issue 28) its CPM script beside the DEM one: the same case runs as CPM
  add_test(NAME cfdem_tutorial_case_cpm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/cfdem-tutorial.sh ${PROJECT_BINARY_DIR}/bin ${TEST_WORK}/cfdem_tutorial_case_cpm 2 cpm)
  set_tests_properties(cfdem_tutorial_case_cpm PROPERTIES LABELS integration TIMEOUT 600 PROCESSORS 2)
  # (issue 23) Archimedes with CFDEM's meaning: a bead settling in water (0/rho, constant/g) reaches the
  # terminal velocity of its buoyant weight V (rho_p - rho_f) g; without the buoyancy it is 67% faster,
  # counted twice 67% slower
  foreach(mode cpm dem)
    add_test(NAME coupled_settling_water_archimedes_${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/settling-water.sh ${PROJECT_BINARY_DIR}/bin
              ${TEST_WORK}/coupled_settling_water_archimedes_${mode} ${mode})
    set_tests_properties(coupled_settling_water_archimedes_${mode} PROPERTIES LABELS integration TIMEOUT 300)
    # CFDEM's Model B with Archimedes (Zhou et al. 2010, set II): the same buoyant terminal velocity
    add_test(NAME coupled_settling_water_archimedes_modelB_${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/settling-water.sh ${PROJECT_BINARY_DIR}/bin
              ${TEST_WORK}/coupled_settling_water_archimedes_modelB_${mode} ${mode} B)
    set_tests_properties(coupled_settling_water_archimedes_modelB_${mode} PROPERTIES LABELS integration TIMEOUT 300)
  endforeach()
  # (issue 13) cmake --install into a temporary prefix; the smoke case runs
  # from there with only P/etc/cfd-cpm.sh on the paths
  add_test(NAME install_prefix_smoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/install-prefix.sh ${PROJECT_BINARY_DIR}
            ${TEST_WORK}/install_prefix_smoke)
  set_tests_properties(install_prefix_smoke PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
  # The bad-input table (tests/bad-inputs/cases.txt): every class of bad input
  # stops with its named error, or runs with its warning, in the piped output
  # and the log; a run ending on a signal fails
  add_test(NAME bad_inputs_table
    COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/bad_inputs.py ${PROJECT_BINARY_DIR}/bin
            ${TEST_WORK}/bad_inputs_table --jobs 2)
  set_tests_properties(bad_inputs_table PROPERTIES LABELS "integration;errors" TIMEOUT 600 PROCESSORS 2)
  # (issue 28, point 7) the no-apt build a cluster user makes: OpenFOAM v1912
  # and LIGGGHTS 3.8 from prefixes the test lays out (an OpenFOAM tree, a
  # LIGGGHTS-PUBLIC checkout), CMake pointed at them, the smoke check and a
  # coupled run, then the wmake build (the first run builds that LIGGGHTS
  # tree's core into the cache, later ones reuse it)
  add_test(NAME no_apt_build_user_prefixes
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-full-openfoam-mode.sh --user-liggghts ${TEST_WORK}/no_apt_build)
  set_tests_properties(no_apt_build_user_prefixes PROPERTIES LABELS integration TIMEOUT 3000 PROCESSORS 2 COST 2000)
  # CFDEM keywords cpmFoam does not have: a message that names them
  add_test(NAME coupled_error_cfdem_keywords
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/cfdem-keyword-errors.sh ${PROJECT_BINARY_DIR}/bin
            ${TEST_WORK}/coupled_error_cfdem_keywords)
  set_tests_properties(coupled_error_cfdem_keywords PROPERTIES LABELS "integration;errors" TIMEOUT 300)

  # (issue 12) any decomposition: the packed bed on 1-4 ranks, split in z, y,
  # both, 3 ranks, scotch, gives the np 1 pressure drop (to the 8 digits of
  # pressureDrop.dat, with the linear solvers at 1e-12); a LIGGGHTS grid that
  # is not the gas's is stopped with both named
  add_test(NAME coupled_packed_bed_decompositions
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/decompositions.sh ${PROJECT_BINARY_DIR}/bin
            ${TEST_WORK}/coupled_packed_bed_decompositions 1e-7)
  set_tests_properties(coupled_packed_bed_decompositions PROPERTIES LABELS integration TIMEOUT 600 PROCESSORS 2)

  # (3) + (4) a bed fluidised at about 2 U_mf: time-averaged pressure drop =
  # bed weight / area; particle count constant; continuity errors small.
  # The time-averaged pressure drop of these small bubbling beds scatters
  # between realisations that differ only in round-off (three coarse CPM
  # runs over 0.3-0.6 s: +1.6%, -2.8%, -3.9%; Model B's 0.1 s block means
  # over 0.3-1 s range from 283 to 400 Pa), so the CPM runs go to 1 s
  # (window 0.3-1 s) and the tolerance is 3%, or 2.5 standard errors of the
  # average (from 0.1 s blocks) where the bed's own scatter is larger.
  set(_bed_mass 0.0152681403)   # 11,664 x 2500 kg/m^3 x pi/6 (1 mm)^3
  set(_fluidized_checks "${CHECK_COUPLED} weight postProcessing/pressureDrop.dat --mass ${_bed_mass} --area 4e-4 --from 0.3 --rtol 0.03 --sigmas 2.5 \
     && ${CHECK_COUPLED} count postProcessing/pressureDrop.dat && ${CHECK_COUPLED} continuity log.cpmFoam")
  # ... and LIGGGHTS' output on the script's schedule (thermo 500 over 5,000 steps)
  coupled_test(coupled_fluidized_bed_cpm 1 fluidizedBed "mode=cpm endTime=1" "${_fluidized_checks} \
     && ${CHECK_COUPLED} thermo-steps log.liggghts --every 500 --last 5000" SETUP fluidized_np1)
  coupled_test(coupled_fluidized_bed_cpm_np2 2 fluidizedBed "mode=cpm endTime=1" "${_fluidized_checks} \
     && ${CHECK_COUPLED} compare postProcessing/pressureDrop.dat ${TEST_WORK}/coupled_fluidized_bed_cpm/CFD/postProcessing/pressureDrop.dat --from 0.3 --rtol 0.05"
    REQUIRES fluidized_np1)
  # the same checks in both modes on a coarser bed (1,620 beads of 2 mm at
  # about 2 U_mf), small enough for DEM's 20 substeps per fluid step
  set(_coarse_checks "${CHECK_COUPLED} weight postProcessing/pressureDrop.dat --mass 0.0169646 --area 4e-4 --from 0.3 --rtol 0.03 --sigmas 2.5 \
     && ${CHECK_COUPLED} count postProcessing/pressureDrop.dat && ${CHECK_COUPLED} continuity log.cpmFoam")
  foreach(mode cpm dem)
    set(_extra "")
    set(_end "endTime=1")
    if(mode STREQUAL "dem")   # DEM stays at 0.6 s (its 20 substeps cost)
      set(_end "")
    endif()
    if(mode STREQUAL "dem")   # 20 DEM steps per coupling step, thermo 2000 over 60,000 steps
      set(_extra " && ${CHECK_COUPLED} thermo-steps log.liggghts --every 2000 --last 60000 --first 20")
    endif()
    coupled_test(coupled_fluidized_bed_coarse_${mode} 1 fluidizedBedCoarse "mode=${mode} ${_end}" "${_coarse_checks}${_extra}")
  endforeach()

  # Model B on the same bed
  coupled_test(coupled_fluidized_bed_cpm_modelB 1 fluidizedBed "mode=cpm modelType=B endTime=1" "${_fluidized_checks}")

  # (issue 12) restart: a run stopped at a write time, killed (SIGKILL)
  # between writes, or sent SIGTERM, resumes with run-app.sh --resume; the
  # stopped and killed ones end bit-identical to an uninterrupted run with
  # the same write times (gas fields, particles, pressure drop, dumps), in
  # CPM and DEM mode (contact history) and on 2 ranks; every one keeps its
  # particles and writes one pressure-drop row per step, no thermo row twice
  set(RESTART_CASE bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/restart-case.sh ${PROJECT_BINARY_DIR}/bin)
  function(restart_test name np case how t2 dump particles)
    add_test(NAME ${name} COMMAND ${RESTART_CASE} ${TEST_CASES}/${case} ${TEST_WORK}/${name} ${np} ${how}
                                  0.02 ${t2} 0.02 ${dump} ${particles} ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 600 PROCESSORS ${np})
  endfunction()
  restart_test(coupled_restart_cpm_stop 1 fluidizedBed stop 0.04 25 11664 --identical)
  restart_test(coupled_restart_cpm_kill 1 fluidizedBed kill 0.06 25 11664 --identical)
  restart_test(coupled_restart_cpm_stop_np2 2 fluidizedBed stop 0.04 25 11664 --identical)
  restart_test(coupled_restart_cpm_term_np2 2 fluidizedBed term 0.06 25 11664)
  restart_test(coupled_restart_dem_stop 1 fluidizedBedCoarse stop 0.04 500 1620 --identical -- mode=dem)
  # (issue 23) an inlet velocity that is a table in time: the resumed clock is the stopped run's to the bit
  restart_test(coupled_restart_cpm_inlet_table 1 fluidizedBed stop 0.04 25 11664 --identical --
    "edit=CFD/0/U:s|^    inlet .*|    inlet { type uniformFixedValue$<SEMICOLON> uniformValue table ((0 (0 0 0.9)) (1 (0 0 1.3)))$<SEMICOLON> }|")
  add_test(NAME coupled_error_resume
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/resume-errors.sh ${PROJECT_BINARY_DIR}/bin ${TEST_WORK}/coupled_error_resume)
  set_tests_properties(coupled_error_resume PROPERTIES LABELS "integration;errors" TIMEOUT 300)
  # faults: NaN/Inf in the gas or the particles, unwritable output, no room
  add_test(NAME coupled_error_faults
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/fault-errors.sh ${PROJECT_BINARY_DIR}/bin ${TEST_WORK}/coupled_error_faults)
  set_tests_properties(coupled_error_faults PROPERTIES LABELS "integration;errors" TIMEOUT 300)

  # case_allrun_test(NAME CASE "ALLRUN ARGS" "CHECKS IN CFD/"): a copy of
  # cases/CASE runs its own Allrun, then the checks run in its CFD/
  set(_allrun_env "PATH=${PROJECT_BINARY_DIR}/bin:$PATH CFDCPM_CASES_COMMON=${PROJECT_SOURCE_DIR}/cases/common \
    CFDCPM_SCRIPTS=${PROJECT_SOURCE_DIR}/scripts OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  function(case_allrun_test name case allrun_args checks)
    set(_work ${TEST_WORK}/${name})
    add_test(NAME ${name}
      COMMAND bash -c "rm -rf ${_work} && mkdir -p ${TEST_WORK} && cp -r ${PROJECT_SOURCE_DIR}/cases/${case} ${_work} \
        && cd ${_work} && export ${_allrun_env} && ./Allrun ${allrun_args} && cd CFD && ${checks}")
    set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 300)
  endfunction()

  # the main case, cases/goldschmidt, through its own Allrun for 10 coupling
  # steps in each mode (DEM: 200 steps of 1e-5 s): it starts, keeps every
  # particle, writes the pressure drop of every step, and ends
  foreach(mode cpm dem)
    case_allrun_test(goldschmidt_main_case_${mode} goldschmidt "${mode} --end 0.002"
      "grep -q '^End' log.cpmFoam && ${CHECK_COUPLED} count postProcessing/pressureDrop.dat \
       && test $(grep -vc '^#' postProcessing/pressureDrop.dat) -eq 10 \
       && grep -q 'particles 24750 (lost 0, outside the mesh 0)' log.cpmFoam")
  endforeach()

  # cases/netl (spec Table 4) starts in both modes: 95,000 particles kept over
  # 2 fluid steps (DEM: 40 steps of 1e-5 s), the front-wall probe written,
  # and validation/netl.py reads the run
  foreach(mode cpm dem)
    case_allrun_test(netl_case_starts_${mode} netl "${mode} --end 0.0004"
      "grep -q '^End' log.cpmFoam && grep -q 'particles 95000 (lost 0, outside the mesh 0)' log.cpmFoam \
       && test -s postProcessing/frontWallVz.0.dat \
       && ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/validation/netl.py . --window 0 0.0004 | grep -q 'bed weight / area 1104.4 Pa'")
  endforeach()

  # ... and its Allrun --resume: a second Allrun refuses the folder, --resume
  # continues from the pair at 0.002 s to 0.004 s (20 rows, none twice), and
  # a --resume of the finished run says so
  set(_work ${TEST_WORK}/goldschmidt_resume)
  add_test(NAME goldschmidt_allrun_resume
    COMMAND bash -c "rm -rf ${_work} && mkdir -p ${TEST_WORK} && cp -r ${PROJECT_SOURCE_DIR}/cases/goldschmidt ${_work} && cd ${_work} \
      && export ${_allrun_env} \
      && sed -i 's/^writeInterval .*/writeInterval   10;/' CFD/system/controlDict \
      && ./Allrun cpm --end 0.002 && test -f CFD/restart/0.002.complete \
      && { if ./Allrun cpm --end 0.004 2> refused.txt; then echo 'a second Allrun ran'; exit 1; fi; } \
      && grep -q 'continue them with --resume' refused.txt \
      && ./Allrun --resume --end 0.004 | tee resumed.txt && grep -q 'resuming the cpm run at t = 0.002 s' resumed.txt \
      && cd CFD && grep -q 'resuming at t = 0.002 s' log.cpmFoam && grep -q '^End' log.cpmFoam \
      && test $(grep -vc '^#' postProcessing/pressureDrop.dat) -eq 20 \
      && test $(grep -v '^#' postProcessing/pressureDrop.dat | cut -d' ' -f1 | sort -u | wc -l) -eq 20 \
      && grep -q 'particles 24750 (lost 0, outside the mesh 0)' log.cpmFoam \
      && cd .. && ./Allrun --resume | tee again.txt && grep -q 'at its end time 0.004 s already' again.txt")
  set_tests_properties(goldschmidt_allrun_resume PROPERTIES LABELS integration TIMEOUT 300)
  # (issue 28) the README's commands: run-main.sh runs in out/goldschmidt-cpm,
  # `run-main.sh --resume` continues that run in place, a DEM --resume with no
  # DEM run says so (--no-deps: no apt inside the tests)
  set(_rm ${TEST_WORK}/run_main)
  add_test(NAME run_main_out_folder_and_resume
    COMMAND bash -c "rm -rf ${_rm} && export CFDCPM_OUT=${_rm} CFDCPM_BUILD_DIR=${PROJECT_BINARY_DIR} \
      OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
      && ${PROJECT_SOURCE_DIR}/scripts/run-main.sh goldschmidt cpm --no-deps --end 0.1 > ${_rm}.first.txt 2>&1 \
      && test -f ${_rm}/goldschmidt-cpm/CFD/restart/0.1.complete \
      && ${PROJECT_SOURCE_DIR}/scripts/run-main.sh --no-deps --resume --end 0.2 > ${_rm}.resumed.txt 2>&1 \
      && grep -q 'resuming the run in ${_rm}/goldschmidt-cpm' ${_rm}.resumed.txt \
      && grep -q 'resuming the cpm run at t = 0.1 s' ${_rm}.resumed.txt \
      && grep -q '^End' ${_rm}/goldschmidt-cpm/CFD/log.cpmFoam \
      && test $(grep -v '^#' ${_rm}/goldschmidt-cpm/CFD/postProcessing/pressureDrop.dat | cut -d' ' -f1 | sort -u | wc -l) -eq 1000 \
      && { if ${PROJECT_SOURCE_DIR}/scripts/run-main.sh goldschmidt dem --no-deps --resume > ${_rm}.dem.txt 2>&1; then exit 1; fi; } \
      && grep -q 'no run of goldschmidt in dem mode' ${_rm}.dem.txt \
      || { tail -n 20 ${_rm}.*.txt; exit 1; }")
  set_tests_properties(run_main_out_folder_and_resume PROPERTIES LABELS integration TIMEOUT 600)

  # the Slurm template, run by hand with Slurm's variables: a copy of the
  # case, stopped by SIGUSR1 (the time limit's signal), resumed by the next job
  add_test(NAME slurm_template_copy_signal_resume
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/sbatch-check.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/bin
            ${TEST_WORK}/slurm_template 2)
  set_tests_properties(slurm_template_copy_signal_resume PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)

  # validation: scripts/run-validation.sh --quick end to end (CPM-SS, CPM-HC and
  # DEM on the quick bed, from scratch): the report, its plots and every metric
  # exist and are finite. Exit 3 (tolerances missed) is an answer, not a failure.
  set(_vwork ${TEST_WORK}/validation_quick)
  add_test(NAME validation_quick_end_to_end
    COMMAND bash -c "rm -rf ${_vwork} && mkdir -p ${_vwork} && CFDCPM_OUT=${_vwork} CFDCPM_BUILD_DIR=${PROJECT_BINARY_DIR} \
        bash ${PROJECT_SOURCE_DIR}/scripts/run-validation.sh --quick --no-build --fresh-dem; rc=$?; \
        [ $rc -eq 0 ] || [ $rc -eq 3 ] || { echo \"run-validation.sh exited $rc\"; exit 1; }; \
        ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_validation_report.py \
        ${_vwork}/validation/quick cpm-ss cpm-hc dem \
        && bash ${PROJECT_SOURCE_DIR}/scripts/compare-runs.sh ${_vwork}/validation/quick/runs/dem \
             ${_vwork}/validation/quick/runs/cpm-ss --case quick --out ${_vwork}/compare | tee ${_vwork}/compare.txt \
        && grep -q 'validate.py: cpm-ss against dem over 0.3-1 s' ${_vwork}/compare.txt \
        && grep -q 'bubble' ${_vwork}/compare.txt && test -s ${_vwork}/compare/report.md \
        && test -s ${_vwork}/compare/plots/circulation.png")
  set_tests_properties(validation_quick_end_to_end PROPERTIES LABELS integration TIMEOUT 900 PROCESSORS 2 COST 500)
endif()
