skinsim_test_folder(LIBS skinsim::traces)
# Exit codes and reports of `skinsim trace diff` (needs the skinsim executable).
add_test(NAME trace_cli_exit_codes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trace_cli_check.sh $<TARGET_FILE:skinsim>
          ${CMAKE_CURRENT_BINARY_DIR}/trace_cli_work)
