# Erosion models (SIEM and Finnie) on the wall patches. Depends on Eigen and on the
# header-only record dem/WallContact.hpp, not on the DEM engine library.
add_library(erosionModels STATIC
  WallMaterial.cpp
  FrictionTable.cpp
  Finnie.cpp
  Siem.cpp
  ErosionAccumulator.cpp
  ErosionAccumulatorState.cpp
  BatchMeans.cpp
)
target_include_directories(erosionModels PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
)
target_link_libraries(erosionModels PUBLIC Eigen3::Eigen)
target_compile_options(erosionModels PRIVATE ${DEMERO_WARNINGS})
set_target_properties(erosionModels PROPERTIES POSITION_INDEPENDENT_CODE ON)

install(TARGETS erosionModels ARCHIVE DESTINATION lib)
install(FILES
  Error.hpp WallMaterial.hpp FrictionTable.hpp Finnie.hpp Siem.hpp ContactMap.hpp
  ErosionAccumulator.hpp BatchMeans.hpp
  DESTINATION include/erosion)
