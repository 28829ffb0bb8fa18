# Client tests (docs/viewing.md): the outputs opened by the programs people use, with the commands
# the docs give. ParaView (pvpython, both XDMF readers) on run.xdmf, ASE on the extended XYZ,
# LAMMPS (2D) on the dump, each compared value for value with the run file (h5py). Label
# `clients`. A test whose client is missing is skipped, except under CI=true, where it fails
# (client.sh); CI installs the clients in .ci/run.
set(CLIENT_SH ${CMAKE_CURRENT_SOURCE_DIR}/client.sh)
set(CLIENT_SCRATCH ${CMAKE_BINARY_DIR}/clients-scratch)
# Debian's own python3 (python3-ase, python3-h5py live there), not one earlier on PATH.
if(EXISTS /usr/bin/python3)
  set(GS_CLIENT_PYTHON /usr/bin/python3)
else()
  set(GS_CLIENT_PYTHON python3)
endif()

function(gs_client_test name interp needs script)
  add_test(NAME clients.${name}
           COMMAND bash ${CLIENT_SH} ${interp} "${needs}"
                   ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:study>
                   ${CLIENT_SCRATCH}/${name})
  set_tests_properties(clients.${name} PROPERTIES LABELS clients SKIP_RETURN_CODE 77
                                                  TIMEOUT 300)
endfunction()

gs_client_test(paraview_xdmf pvpython "py:h5py py:paraview.simple" paraview_xdmf.py)
gs_client_test(ase_xyz ${GS_CLIENT_PYTHON} "py:ase py:h5py py:numpy" ase_xyz.py)
gs_client_test(lammps_2d ${GS_CLIENT_PYTHON} "prog:lmp prog:awk py:h5py py:numpy" lammps_2d.py)
