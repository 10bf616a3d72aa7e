# fast_serial_test compares numerics' compiled-in SUNDIALS operations with the stock ones.
skinsim_test_folder(LIBS skinsim::numerics SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
