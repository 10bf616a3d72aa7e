# fast_serial_test compares numerics' compiled-in SUNDIALS operations with the stock ones.
skinsim_test_folder(LIBS skinsim::numerics ${SKINSIM_SUNDIALS_LIBS})
