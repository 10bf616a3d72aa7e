# End-to-end checks of the `skinsim` command: reproducibility across processes and the
# paper's scenarios against their golden traces (traces/golden/).
set(apps_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME run_determinism_two_processes
  COMMAND bash ${apps_dir}/run_determinism.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
file(GLOB golden_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/traces/golden/*)
foreach(dir ${golden_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    add_test(NAME golden_${name}
      COMMAND bash ${apps_dir}/golden_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR} ${name})
    set_tests_properties(golden_${name} PROPERTIES TIMEOUT 900)
  endif()
endforeach()
add_test(NAME install_find_package
  COMMAND bash ${apps_dir}/install_check.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
find_program(SKINSIM_MPIRUN NAMES mpirun mpiexec)
if(SKINSIM_MPIRUN)
  add_test(NAME study_mpi_one_vs_two_and_resume
    COMMAND bash ${apps_dir}/study_mpi_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR} ${SKINSIM_MPIRUN})
  set_tests_properties(study_mpi_one_vs_two_and_resume PROPERTIES TIMEOUT 600)
  if(SKINSIM_SANITIZE)
    # OpenMPI does not free what MPI_Init allocates (much of it in plugins unloaded at
    # MPI_Finalize, so no suppression can name them): leak checking off for this script
    # only. The runner's own memory is leak-checked in-process by sweep_tests.
    set_tests_properties(study_mpi_one_vs_two_and_resume PROPERTIES
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
add_test(NAME interference_study_ci
  COMMAND bash ${apps_dir}/interference_study_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(interference_study_ci PROPERTIES TIMEOUT 300)
add_test(NAME worlds_generate_and_study
  COMMAND bash ${apps_dir}/worlds_study_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(worlds_generate_and_study PROPERTIES TIMEOUT 300)
# Issue 15: planning on generated worlds, default suite (30 worlds, and the same with
# --shuffle) and long (320 worlds; Kp 25 and another servo phase; 20 at circuit fidelity);
# floors in docs/experiments.md.
add_test(NAME worlds_regressions
  COMMAND bash ${apps_dir}/worlds_regressions_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(worlds_regressions PROPERTIES TIMEOUT 300)
# A study of kind worlds and its floors: MIN_CORRECT MAX_CONTACT MAX_TIMEOUT (ratchets).
function(worlds_planning_test name study min_correct max_contact max_timeout timeout)
  add_test(NAME ${name}
    COMMAND bash ${apps_dir}/worlds_planning_check.sh $<TARGET_FILE:skinsim>
      ${PROJECT_SOURCE_DIR}/studies/${study} ${min_correct} ${max_contact} ${max_timeout})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ${ARGN})
endfunction()
worlds_planning_test(worlds_ci_planning worlds-ci.yaml 30 0 0 600)
worlds_planning_test(worlds_shuffle_planning worlds-shuffle.yaml 30 0 0 600)
worlds_planning_test(worlds_long_planning worlds.yaml 318 1 0 3600 LABELS long)
worlds_planning_test(worlds_variants_planning worlds-variants.yaml 120 0 0 3600 LABELS long)
worlds_planning_test(worlds_circuit_planning worlds-circuit.yaml 20 0 0 7200 LABELS long)
# Issue 21: the hostile-input corpus (tests/apps/hostile/*.cases, one case per line), the
# signals (SIGINT/SIGTERM stop run, timing, study cleanly: 130/143, no staging left) and
# the outputs that used to be lost (no obstacle, invalid UTF-8 in the name).
add_test(NAME hostile_inputs
  COMMAND bash ${apps_dir}/hostile_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(hostile_inputs PROPERTIES TIMEOUT 300)
add_test(NAME signals_stop_cleanly
  COMMAND bash ${apps_dir}/signal_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(signals_stop_cleanly PROPERTIES TIMEOUT 300)
add_test(NAME outputs_not_lost
  COMMAND bash ${apps_dir}/outputs_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(outputs_not_lost PROPERTIES TIMEOUT 300)
# Issue 21: out-of-range keys refused alike by validate and run; output, event and stall
# guards; an edited study case file recomputed on --resume.
add_test(NAME plausibility_and_guards
  COMMAND bash ${apps_dir}/plausibility_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(plausibility_and_guards PROPERTIES TIMEOUT 300)
