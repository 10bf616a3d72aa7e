# scheduler: three libraries, dependencies one way (kernel <- cosim <- timing):
#   kernel  the discrete-event kernel: event order, shuffle mode, periodic clocks, the
#           continuous-model hand-off, run status, observer hook, stall watch (core only);
#   cosim   the co-simulation master: the plant, the buses and the processes of a run;
#   timing  the timing model, its analysis and its verification by co-simulation.
# All three keep their public headers under skinsim/scheduler/.
add_subdirectory(kernel)
add_subdirectory(cosim)
add_subdirectory(timing)
