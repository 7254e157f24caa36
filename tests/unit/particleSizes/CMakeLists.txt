add_executable(particleSizesTests SizeDistributionsTest.cpp)
target_link_libraries(particleSizesTests PRIVATE particleSizes GTest::gtest_main)
target_compile_options(particleSizesTests PRIVATE ${DEMERO_WARNINGS})
gtest_discover_tests(particleSizesTests TEST_PREFIX "particleSizes.")
