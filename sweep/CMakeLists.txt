# sweep: studies (STUDY.yaml -> cases), the case runner (local threads, MPI ranks),
# resumable per-case results, the results table, JSON summary and plots.
# MPI (OpenMPI) is linked always but initialised only under mpirun (sweep/mpi.h).
find_package(MPI REQUIRED COMPONENTS CXX)
file(GLOB sweep_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(sweep SOURCES ${sweep_sources}
  PUBLIC_DEPS skinsim::core skinsim::scenario skinsim::hardware_models skinsim::traces
              skinsim::cosim skinsim::timing skinsim::worlds
  PRIVATE_DEPS MPI::MPI_CXX Threads::Threads yaml-cpp nlohmann_json::nlohmann_json)
