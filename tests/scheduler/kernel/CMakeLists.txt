skinsim_test_folder(LIBS skinsim::kernel)
