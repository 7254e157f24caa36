# Particle size distributions of the injectors (the samplers of OpenFOAM v1912's
# distributionModels and the project's own truncated laws), plain C++17.
add_library(particleSizes STATIC SizeDistributions.cpp)
target_include_directories(particleSizes PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(particleSizes PRIVATE ${DEMERO_WARNINGS})
