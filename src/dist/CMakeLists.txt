# The MPI job (OpenMPI): rank, size, collectives. job.cc never links MPI: under mpirun it loads the
# module libswarmnav_dist_mpi.so (mpi_backend.cc, the only code that calls MPI), so plain runs, the
# plugin library and its hosts start without libmpi. Without MPI (SWARMNAV_WITH_MPI off) every
# process is a job of one.
include(GNUInstallDirs)
add_library(swarmnav_dist STATIC job.cc)
target_include_directories(swarmnav_dist PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmnav_dist PUBLIC swarmnav_core PRIVATE ${CMAKE_DL_LIBS})
if(SWARMNAV_WITH_MPI)
  add_library(swarmnav_dist_mpi MODULE mpi_backend.cc)
  target_include_directories(swarmnav_dist_mpi PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(swarmnav_dist_mpi PRIVATE MPI::MPI_C)
  target_compile_definitions(swarmnav_dist PRIVATE SWARMNAV_WITH_MPI=1)
endif()
