# Every third-party library comes from Debian's packages (setup.sh installs them).
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)   # libtomlplusplus-dev: scene files
find_package(CLI11 REQUIRED)          # libcli11-dev: the command line
find_package(PNG REQUIRED)            # libpng-dev: pictures
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)        # libsqlite3-dev: the results store
find_package(ZLIB REQUIRED)           # zlib1g-dev: the store's copies of the files a report is made from
find_package(GSL REQUIRED)            # libgsl-dev: the ensembles' statistics, the Mohr-Coulomb fit
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # libeigen3-dev: the hazard module's regressions
find_package(NLopt CONFIG REQUIRED)   # libnlopt-cxx-dev: the calibration (its C library; nlopt.hpp wraps it)
if(SUFFOSION_MPI)
  find_package(MPI COMPONENTS CXX)    # libopenmpi-dev, optional: `mpirun suffosion atlas` (app/mpi_farm.hpp)
endif()
if(SUFFOSION_TESTS)
  find_package(Catch2 2 REQUIRED)     # catch2 (v2): tests
  include(Catch)
endif()
