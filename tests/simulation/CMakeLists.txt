# skinsim::Simulation: stepping, probes, changes between steps, against batch runs.
skinsim_test_folder(LIBS skinsim::simulation skinsim::scenario skinsim::cosim skinsim::traces
  skinsim::report
  skinsim::models)
