# worlds: random test worlds with their own oracle (docs/worlds.md). Obstacles, start and
# target are drawn from a seeded stream per world; each world is labelled reached or
# unreachable from the true C-space map by a conservative flood fill, and carries Bug2's
# path-length bound. Depends on models (World, C-space), scenario (the base scenario and
# its parameter structs) and traces (number text); never on the controller or scheduler.
file(GLOB worlds_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(worlds SOURCES ${worlds_sources}
  PUBLIC_DEPS skinsim::core skinsim::models skinsim::scenario
  PRIVATE_DEPS skinsim::traces)
