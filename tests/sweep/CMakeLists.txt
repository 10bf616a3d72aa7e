skinsim_test_folder(LIBS skinsim::sweep)
