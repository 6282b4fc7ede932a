# Unit tests (label unit): physics of the pieces, flight software in closed loop, decks,
# output. They run the slosh6 executable for the command-line checks.
add_executable(slosh6_unit_tests
  unit/test_main.cpp
  unit/TestGeometry.cpp
  unit/TestRigidBody.cpp
  unit/TestAnalogs.cpp
  unit/TestFlightSoftware.cpp
  unit/TestDeckErrors.cpp
  unit/TestHistoryOutput.cpp
)
target_link_libraries(slosh6_unit_tests PRIVATE slosh6_coupling slosh6_core GTest::gtest
                      slosh6_warnings)
target_compile_definitions(slosh6_unit_tests PRIVATE
  SLOSH6_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SLOSH6_BINARY="$<TARGET_FILE:slosh6>")
add_dependencies(slosh6_unit_tests slosh6)
include(GoogleTest)
gtest_discover_tests(slosh6_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The deck reference in input/REFERENCE.md is what `slosh6 keys` prints from the schema.
add_test(NAME deck_reference_is_current
         COMMAND sh -c "\"$<TARGET_FILE:slosh6>\" keys | diff -u \"${PROJECT_SOURCE_DIR}/input/REFERENCE.md\" - \
                        || { echo 'input/REFERENCE.md is stale: regenerate with slosh6 keys'; exit 1; }")
set_tests_properties(deck_reference_is_current PROPERTIES LABELS unit)

# Output survives SIGKILL and SIGTERM; the plot script reads a real history.
set(SLOSH6_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with h5py, numpy and matplotlib")
add_test(NAME history_survives_kill
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/killed_run.sh $<TARGET_FILE:slosh6>
                 ${PROJECT_SOURCE_DIR}/input/ci/small_vehicle.yaml ${SLOSH6_PYTHON})
set_tests_properties(history_survives_kill PROPERTIES LABELS "unit;io" TIMEOUT 120)
add_test(NAME plot_history_reads_run
         COMMAND sh -c "\"$<TARGET_FILE:slosh6>\" run \"${PROJECT_SOURCE_DIR}/input/ci/small_vehicle.yaml\" \
                          --set simulation.end_time=20 --output plot_test 2>/dev/null \
                        && \"${SLOSH6_PYTHON}\" \"${PROJECT_SOURCE_DIR}/postproc/plot_history.py\" \
                          plot_test/history.h5 -o plot_test/plot.png && test -s plot_test/plot.png")
set_tests_properties(plot_history_reads_run PROPERTIES LABELS "unit;io")

# Solver pieces (serial).
add_executable(slosh6_solver_tests
  unit/test_main.cpp
  solver/TestPlic.cpp
  solver/TestCurvature.cpp
  solver/TestEmbeddedGeometry.cpp
  solver/TestFaceDensity.cpp
  solver/TestStokesLayer.cpp
  solver/TestLevelSearch.cpp
)
target_link_libraries(slosh6_solver_tests PRIVATE slosh6_solver GTest::gtest slosh6_warnings)
gtest_discover_tests(slosh6_solver_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# MPI tests: the same executable on 1 and 2 ranks (label mpi).
add_executable(slosh6_mpi_tests
  mpi/test_mpi_main.cpp
  mpi/TestPressureSolver.cpp
  mpi/TestStencilOperator.cpp
  mpi/TestTankFlow.cpp
  mpi/TestTankValidation.cpp
  mpi/TestWallWetting.cpp
  mpi/TestGhostExchange.cpp
  mpi/TestMomentumTransport.cpp
  mpi/TestCollectiveFailure.cpp
)
target_link_libraries(slosh6_mpi_tests PRIVATE slosh6_flow GTest::gtest slosh6_warnings)
set(SLOSH6_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
foreach(ranks 1 2)
  add_test(NAME mpi_solver_${ranks}_ranks
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe
                   $<TARGET_FILE:slosh6_mpi_tests> --gtest_filter=-Validation.*)
  set_tests_properties(mpi_solver_${ranks}_ranks PROPERTIES LABELS mpi TIMEOUT 600
                       ENVIRONMENT "${SLOSH6_MPI_ENV}")
endforeach()
# Repeatability where a coarse multigrid cell has children on 3 and 4 ranks (2 x 2 grid).
add_test(NAME mpi_solver_repeat_4_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 --oversubscribe
                 $<TARGET_FILE:slosh6_mpi_tests> --gtest_filter=PressureSolver.SolutionRepeatsBitwise)
set_tests_properties(mpi_solver_repeat_4_ranks PROPERTIES LABELS mpi TIMEOUT 300
                     ENVIRONMENT "${SLOSH6_MPI_ENV}")
# Validation of the CFD solver against theory at CI resolution (2 ranks, one test each).
foreach(case RectangularTankSloshFrequencyAndMomentumBalance CylinderSloshFrequencyMatchesSp106
             StaticDropLaplacePressure ZeroGravityMeniscusMeetsTheContactAngle
             SpinUpReachesSeed2Paraboloid)
  add_test(NAME validation_${case}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
                   $<TARGET_FILE:slosh6_mpi_tests> --gtest_filter=Validation.${case})
  set_tests_properties(validation_${case} PROPERTIES LABELS validation TIMEOUT 900
                       ENVIRONMENT "${SLOSH6_MPI_ENV}")
endforeach()
# Scripts that run `slosh6 tank` on a deck through mpiexec and check the files it writes.
function(add_tank_script_test name script deck timeout)
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${script} $<TARGET_FILE:slosh6>
                   ${PROJECT_SOURCE_DIR}/input/tank/${deck} ${SLOSH6_PYTHON}
                   ${MPIEXEC_EXECUTABLE})
  set_tests_properties(${name} PROPERTIES LABELS "mpi;io" TIMEOUT ${timeout}
                       ENVIRONMENT "${SLOSH6_MPI_ENV}")
endfunction()
add_tank_script_test(tank_fields_and_restart tank_fields.sh hydrostatic_box.yaml 300)
add_tank_script_test(tank_checkpoint_restart tank_restart.sh slosh_box.yaml 300)
add_tank_script_test(tank_divergence_keeps_its_state tank_divergence.sh slosh_box.yaml 120)
