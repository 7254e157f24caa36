# DEM benchmark program (run through benchmarks/dem/Allrun).
add_executable(demBenchmark demBenchmark.cpp)
target_link_libraries(demBenchmark PRIVATE demEngine erosionModels)
target_compile_options(demBenchmark PRIVATE ${DEMERO_WARNINGS})
