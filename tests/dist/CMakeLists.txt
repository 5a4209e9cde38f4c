# limited_run: runs a program under a file-size limit with SIGXFSZ ignored (a full disk's
# failed write, without filling a disk), for the fault tests of checks/mpi_faults.sh.
add_executable(limited_run limited_run.cpp)
