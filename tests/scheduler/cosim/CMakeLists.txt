# cost_sampler_test reads a private header of cosim (scheduler/cosim/src/), hence the
# libraries behind it.
skinsim_test_folder(LIBS skinsim::cosim skinsim::kernel skinsim::scenario skinsim::traces
  skinsim::hardware_models skinsim::models skinsim::controller)
