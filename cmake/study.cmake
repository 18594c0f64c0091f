# study.cmake - what `hevsim sweep` and `hevsim optimize` link (docs/sweep.md),
# included once from CMakeLists.txt after the hevsim target.
#   Threads  sweep --jobs N: variants on POSIX threads (always).
#   MPI      HEV_WITH_MPI (on when an MPI C library is found, e.g. Debian's
#            libopenmpi-dev): `mpirun -np N hevsim sweep ...` spreads the
#            variants over ranks (src/cli/sweep_mpi.c).
#   NLopt    HEV_WITH_NLOPT (on when libnlopt-dev's pkg-config file is found):
#            `hevsim optimize` (src/cli/cmd_optimize.c).
find_package(Threads REQUIRED)
target_link_libraries(hevsim PRIVATE Threads::Threads)

find_package(MPI COMPONENTS C QUIET)
option(HEV_WITH_MPI "sweep under mpirun (Open MPI)" ${MPI_C_FOUND})
if(HEV_WITH_MPI)
  if(NOT MPI_C_FOUND)
    message(FATAL_ERROR "HEV_WITH_MPI=ON but no MPI C library was found (apt-get install libopenmpi-dev)")
  endif()
  target_link_libraries(hevsim PRIVATE MPI::MPI_C)
  target_compile_definitions(hevsim PRIVATE HEV_WITH_MPI)
  find_program(HEV_MPIRUN NAMES mpirun mpiexec)
endif()

pkg_check_modules(NLOPT QUIET IMPORTED_TARGET nlopt)
option(HEV_WITH_NLOPT "hevsim optimize (NLopt)" ${NLOPT_FOUND})
if(HEV_WITH_NLOPT)
  if(NOT NLOPT_FOUND)
    message(FATAL_ERROR "HEV_WITH_NLOPT=ON but NLopt was not found (apt-get install libnlopt-dev)")
  endif()
  target_link_libraries(hevsim PRIVATE PkgConfig::NLOPT)
  target_compile_definitions(hevsim PRIVATE HEV_WITH_NLOPT)
endif()
message(STATUS "hevsim studies: threads yes, MPI ${HEV_WITH_MPI}, NLopt ${HEV_WITH_NLOPT}")
