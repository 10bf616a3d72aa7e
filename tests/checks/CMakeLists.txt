# The consistency checks (checks/): each check against its scenarios and a closed form.
skinsim_test_folder(LIBS skinsim::checks skinsim::scenario)
