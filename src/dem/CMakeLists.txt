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
  EngineMultirate.cpp
  Clearance.cpp
  Restart.cpp
)
target_include_directories(demEngine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(demEngine PUBLIC Eigen3::Eigen)
target_compile_options(demEngine PRIVATE ${DEMERO_WARNINGS})
set_target_properties(demEngine PROPERTIES POSITION_INDEPENDENT_CODE ON)
