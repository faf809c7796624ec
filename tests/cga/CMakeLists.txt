find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
horopter_add_test(NAME test_cga MODULE cga
  SOURCES test_oracle.cpp test_algebra.cpp test_entities.cpp test_versors.cpp test_jacobians.cpp test_properties.cpp test_contracts.cpp
  LIBS horopter::cga nlohmann_json::nlohmann_json Eigen3::Eigen)
