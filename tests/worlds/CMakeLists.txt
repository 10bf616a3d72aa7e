skinsim_test_folder(LIBS skinsim::worlds skinsim::scenario skinsim::models)
