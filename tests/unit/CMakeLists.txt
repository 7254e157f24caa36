# Unit tests (GoogleTest through ctest). Each module has its own folder.
find_package(GTest REQUIRED)
include(GoogleTest)
foreach(dir dem erosion fluidForces particleSizes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
