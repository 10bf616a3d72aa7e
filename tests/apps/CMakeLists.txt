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
  COMMAND bash ${apps_dir}/install_check.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    ${Python3_EXECUTABLE})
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
# A shell check of the skinsim command: SCRIPT SKINSIM SOURCE_DIR, 300 s.
function(app_script_test name script)
  add_test(NAME ${name}
    COMMAND bash ${apps_dir}/${script} $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()
app_script_test(interference_study_ci interference_study_check.sh)
app_script_test(worlds_generate_and_study worlds_study_check.sh)
# Issue 15: planning on generated worlds, default suite (30 worlds, and the same with
# --shuffle) and long (320 worlds; Kp 25 and another servo phase; 20 at circuit fidelity);
# floors in docs/experiments.md.
app_script_test(worlds_regressions worlds_regressions_check.sh)
# A study of kind worlds and its floors: MIN_CORRECT MAX_CONTACT MAX_TIMEOUT (ratchets).
function(worlds_planning_test name study min_correct max_contact max_timeout timeout)
  add_test(NAME ${name}
    COMMAND bash ${apps_dir}/worlds_planning_check.sh $<TARGET_FILE:skinsim>
      ${PROJECT_SOURCE_DIR}/studies/${study} ${min_correct} ${max_contact} ${max_timeout})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ${ARGN})
endfunction()
worlds_planning_test(worlds_ci_planning worlds-ci.yaml 30 0 0 600)
worlds_planning_test(worlds_shuffle_planning worlds-shuffle.yaml 30 0 0 600)
worlds_planning_test(worlds_long_planning worlds.yaml 319 1 0 3600 LABELS long)
worlds_planning_test(worlds_variants_planning worlds-variants.yaml 120 0 0 3600 LABELS long)
worlds_planning_test(worlds_circuit_planning worlds-circuit.yaml 20 0 0 7200 LABELS long)
# Issue 16 part 4: the fault campaign (69 cases on the rectangle experiment, about 200 s of
# CPU, 140 s of it the VCO drifts and their base at circuit fidelity): the base raises no
# alarm, the seeded timing faults are caught, the score.
app_script_test(faults_campaign faults_campaign_check.sh)
# 69 whole runs (the VCO drifts at circuit fidelity): more than the scripts' 300 s on a
# loaded machine.
set_tests_properties(faults_campaign PROPERTIES TIMEOUT 900)
# The random faults' campaign (seeded generator, docs/verification.md "Random faults").
add_test(NAME faults_random_campaign
  COMMAND bash ${apps_dir}/faults_campaign_check.sh $<TARGET_FILE:skinsim> ${PROJECT_SOURCE_DIR}
    studies/faults-random.yaml 40 15 0.85)
set_tests_properties(faults_random_campaign PROPERTIES TIMEOUT 900 LABELS long)
# Issue 21: the hostile-input corpus (tests/apps/hostile/*.cases, one case per line), the
# signals (SIGINT/SIGTERM stop run, timing, study cleanly: 130/143, no staging left) and
# the outputs that used to be lost (no obstacle, invalid UTF-8 in the name).
app_script_test(hostile_inputs hostile_check.sh)
app_script_test(signals_stop_cleanly signal_check.sh)
app_script_test(outputs_not_lost outputs_check.sh)
# Issue 21: out-of-range keys refused alike by validate and run; output, event and stall
# guards; an edited study case file recomputed on --resume.
app_script_test(plausibility_and_guards plausibility_check.sh)
# Issue 19: the run viewer in headless Chromium (skipped, 77, only without Chromium).
app_script_test(viewer_in_browser viewer_check.sh)
set_tests_properties(viewer_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
# Issue 19 part 3: digital.vcd against the CSV traces, digital.gtkw, digital.fst.
app_script_test(waves_vcd_gtkw_fst waves_check.sh)
# Issue 19 part 5: docs/traces.md's file table against a run folder, the CSV style.
app_script_test(traces_doc_lists_run_files traces_doc_check.sh)
# Issue 16 part 2: skinsim check and the consistency findings in skinsim timing.
app_script_test(check_command check_command_check.sh)
# The gtest programs of this folder: the schema's ranges refused alike by every command
# that loads a scenario (driving the skinsim command; a sample in the default suite, every
# key in the long one), and (Issue 21) the command line in-process as the CLI fuzzer runs it
# (fuzz/cli_harness.h): the harness's own rules and every input the fuzzer kept in
# fuzz/corpus/cli-crashes/.
skinsim_test_folder(LIBS skinsim::scenario skinsim::report skinsim_cli)
target_include_directories(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
foreach(t apps_tests apps_long_tests)
  add_dependencies(${t} skinsim)
  target_compile_definitions(${t} PRIVATE SKINSIM_EXE="$<TARGET_FILE:skinsim>")
endforeach()
# Issue 17: the envelope tables' cache folder, warm reads and --no-cache from the CLI.
app_script_test(table_cache_cli table_cache_check.sh)
