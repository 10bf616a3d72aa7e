skinsim_test_folder(LIBS skinsim::timing skinsim::cosim skinsim::kernel skinsim::scenario skinsim::traces)
