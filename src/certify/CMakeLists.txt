skateproof_layer(certify SOURCES certify.cpp certificate.cpp
                 DEPS skateproof::transverse skateproof::scalar skateproof::model TBB::tbb
                      nlohmann_json::nlohmann_json)

if(SKATEPROOF_BUILD_BENCHMARKS)
  add_executable(bench_certify bench_certify.cpp)
  target_link_libraries(bench_certify PRIVATE skateproof::certify)
  target_compile_definitions(bench_certify PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
