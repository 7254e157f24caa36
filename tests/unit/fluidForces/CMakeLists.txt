add_executable(fluidForcesTests DragLawsTest.cpp DragRelaxationTest.cpp TurbulentDispersionTest.cpp)
target_link_libraries(fluidForcesTests PRIVATE fluidForces demEngine GTest::gtest_main)
target_compile_options(fluidForcesTests PRIVATE ${DEMERO_WARNINGS})
gtest_discover_tests(fluidForcesTests TEST_PREFIX "fluidForces.")
