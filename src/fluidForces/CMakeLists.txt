# Fluid-particle force laws of the coupling (drag), plain C++17.
add_library(fluidForces STATIC DragLaws.cpp)
target_include_directories(fluidForces PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(fluidForces PRIVATE ${DEMERO_WARNINGS})
