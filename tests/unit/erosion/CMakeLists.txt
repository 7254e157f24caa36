# Unit tests of the erosion models (synthetic contact records, no DEM engine).
add_executable(erosionUnitTests
  FinnieTest.cpp
  SiemTest.cpp
  AccumulatorTest.cpp
  BatchMeansTest.cpp
)
target_link_libraries(erosionUnitTests PRIVATE erosionModels GTest::gtest_main)
target_compile_options(erosionUnitTests PRIVATE ${DEMERO_WARNINGS})
gtest_discover_tests(erosionUnitTests TEST_PREFIX "erosion." DISCOVERY_TIMEOUT 60)

# DEM-driven tests: the erosion observer on the DEM engine (links both libraries; the
# erosion library itself does not depend on the engine).
if(TARGET demEngine)
  add_executable(erosionDemTests SiemDemTest.cpp)
  target_link_libraries(erosionDemTests PRIVATE erosionModels demEngine GTest::gtest_main)
  target_compile_options(erosionDemTests PRIVATE ${DEMERO_WARNINGS})
  gtest_discover_tests(erosionDemTests TEST_PREFIX "erosion." DISCOVERY_TIMEOUT 60)
endif()
