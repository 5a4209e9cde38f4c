# MPI (docs/mpi.md), label mpi: montecarlo, table and map under `mpirun -np 2` and `-np 3`
# (oversubscribed) give the bytes of one process (checks/mpi.cmake); a worker killed in the
# middle of a campaign ends the whole job (Open MPI), the records that reached rank 0 are kept,
# and --resume under mpirun reaches the same bytes.
# OpenMPI refuses to run as root unless told; CI runs as root, so the two variables are set in
# these tests' environment only. Included by checks/CMakeLists.txt.
if(NOT SKATEPROOF_MPI OR NOT MPIEXEC_EXECUTABLE)
  return()
endif()
set(_mpi_dir ${CMAKE_CURRENT_BINARY_DIR}/mpi)
set(_mpi_script ${CMAKE_CURRENT_SOURCE_DIR}/mpi.cmake)
set(_mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
set(_mpi_input_montecarlo ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/short-proven.toml)
set(_mpi_input_table ${PROJECT_SOURCE_DIR}/data/grids/small.toml)
set(_mpi_input_map ${PROJECT_SOURCE_DIR}/data/slices/small.toml)
foreach(mode montecarlo table map)
  set(_common -DEXE=$<TARGET_FILE:skateproof> -DMODE=${mode} -DINPUT=${_mpi_input_${mode}}
              -DROOT=${PROJECT_SOURCE_DIR} -DCAMPAIGN=${_mpi_dir}/campaign.toml)
  add_test(NAME mpi:${mode}:one-process
           COMMAND ${CMAKE_COMMAND} ${_common} -DWORK=${_mpi_dir}/${mode}-one -P ${_mpi_script})
  set_tests_properties(mpi:${mode}:one-process PROPERTIES LABELS mpi TIMEOUT 300
                       FIXTURES_SETUP mpi-${mode})
  set(_runs np2 np3)
  if(mode STREQUAL "montecarlo")
    list(APPEND _runs killed-worker)
  endif()
  foreach(run IN LISTS _runs)
    set(_extra -DNP=3)
    if(run STREQUAL "np2")
      set(_extra -DNP=2)
    elseif(run STREQUAL "killed-worker")
      list(APPEND _extra -DKILL=1:4)
    endif()
    add_test(NAME mpi:${mode}:${run}
             COMMAND ${CMAKE_COMMAND} ${_common} -DMPIEXEC=${MPIEXEC_EXECUTABLE} ${_extra}
                     -DREF=${_mpi_dir}/${mode}-one -DWORK=${_mpi_dir}/${mode}-${run}
                     -P ${_mpi_script})
    set_tests_properties(mpi:${mode}:${run} PROPERTIES LABELS mpi TIMEOUT 300
                         FIXTURES_REQUIRED mpi-${mode} ENVIRONMENT "${_mpi_env}")
  endforeach()
endforeach()

# Faults (checks/mpi_faults.sh): SIGINT to mpirun for the three commands, SIGTERM to every rank,
# a file-size limit on runs.rec (one process and rank 0 of three), a worker stopped by SIGSTOP,
# workers that cannot make the output folder, an input error printed once.
foreach(fault sigint-montecarlo sigint-table sigint-map sigterm-ranks disk-one disk-mpi stall
              rank0-alone)
  add_test(NAME mpi:fault:${fault}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_faults.sh ${fault} $<TARGET_FILE:skateproof>
                   ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:limited_run> ${PROJECT_SOURCE_DIR}
                   ${_mpi_dir}/campaign.toml ${_mpi_dir}/montecarlo-one ${_mpi_dir}/fault-${fault})
  set_tests_properties(mpi:fault:${fault} PROPERTIES LABELS mpi TIMEOUT 300
                       FIXTURES_REQUIRED "mpi-montecarlo;mpi-table" ENVIRONMENT "${_mpi_env}")
endforeach()
