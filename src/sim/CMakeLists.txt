skateproof_layer(sim SOURCES plant.cpp scenario.cpp closed_loop.cpp output.cpp report.cpp
                 DEPS skateproof::control skateproof::reference skateproof::model
                      Boost::boost nlohmann_json::nlohmann_json)
if(SKATEPROOF_BUILD_BENCHMARKS)
  add_executable(skateproof_bench_sim bench_sim.cpp)
  target_link_libraries(skateproof_bench_sim PRIVATE skateproof::sim)
endif()
