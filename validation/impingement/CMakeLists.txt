# Calibration study of physics 3.4 (E_Finnie / E_s of single impacts); run with ./Allrun.
if(TARGET demEngine AND TARGET erosionModels)
  add_executable(impingement impingement.cpp)
  target_include_directories(impingement PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/erosion)
  target_link_libraries(impingement PRIVATE erosionModels demEngine)
  target_compile_options(impingement PRIVATE ${DEMERO_WARNINGS})
endif()
