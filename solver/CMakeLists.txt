# Tank CFD solver: two-phase VOF Navier-Stokes with surface tension on PETSc.
# Numerical kernels (serial, unit-tested piece by piece) and the PETSc layer ...
add_library(slosh6_solver STATIC
  Plic.cpp
  HeightFunctions.cpp
  EmbeddedGeometry.cpp
  TankDomain.cpp
  StencilOperator.cpp
  PressureSolver.cpp
  StokesLayer.cpp
  LevelSearch.cpp
)
target_include_directories(slosh6_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slosh6_solver PUBLIC slosh6_core PkgConfig::PETSC MPI::MPI_CXX hdf5::hdf5
                      PRIVATE slosh6_warnings)

# ... and the flow solver composed from them.
add_library(slosh6_flow STATIC
  CollectiveFailure.cpp
  FaceDensity.cpp
  Projection.cpp
  MomentumPredictor.cpp
  WallLayers.cpp
  VofAdvection.cpp
  WallWetting.cpp
  TimeStep.cpp
  InitialCondition.cpp
  TankIntegrals.cpp
  TankFlowSolver.cpp
  TankCheckpoint.cpp
  FieldOutput.cpp
  TankHistory.cpp
  TankRun.cpp
  CfdFluidModel.cpp
)
target_link_libraries(slosh6_flow PUBLIC slosh6_solver PRIVATE slosh6_warnings)
target_compile_definitions(slosh6_flow PRIVATE SLOSH6_VERSION="${PROJECT_VERSION}")
