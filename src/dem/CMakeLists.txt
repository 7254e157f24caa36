# DEM engine library (plain C++17 + Eigen, no OpenFOAM).
add_library(demEngine STATIC
  Materials.cpp
  ContactDamping.cpp
  WallMesh.cpp
  Engine.cpp
  EngineTimeStep.cpp
  EngineParticles.cpp
  EngineNeighbours.cpp
  EngineForces.cpp
  EngineWallForces.cpp
  PairBlock.cpp
  Integrate.cpp
  EngineMultirate.cpp
  EngineMultirateClearance.cpp
  Clearance.cpp
  Restart.cpp
)
target_include_directories(demEngine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(demEngine PUBLIC Eigen3::Eigen)
target_compile_options(demEngine PRIVATE ${DEMERO_WARNINGS})
set_target_properties(demEngine PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The pair kernel and the integration are vectorised: every branch of the
# contact law is a selection, which the compiler may compute on both sides (no
# errno from sqrt, no trapping floating point assumed); no contraction into
# fused multiply-adds, so that their AVX-512, AVX2 and baseline versions give
# the same bits.
set_source_files_properties(PairBlock.cpp Integrate.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
