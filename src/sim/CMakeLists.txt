skateproof_layer(sim SOURCES plant.cpp scenario.cpp closed_loop.cpp output.cpp report.cpp
                 DEPS skateproof::control skateproof::reference skateproof::model
                      Boost::boost nlohmann_json::nlohmann_json)
# Monte-Carlo campaigns (issue 7): predicted bounds from certify + io/bounds, runs on oneTBB.
target_sources(skateproof_sim PRIVATE campaign.cpp)
target_link_libraries(skateproof_sim PUBLIC skateproof::certify skateproof::io TBB::tbb)
if(SKATEPROOF_BUILD_BENCHMARKS)
  add_executable(skateproof_bench_sim bench_sim.cpp)
  target_link_libraries(skateproof_bench_sim PRIVATE skateproof::sim)
  add_executable(skateproof_bench_campaign bench_campaign.cpp)
  target_link_libraries(skateproof_bench_campaign PRIVATE skateproof::sim)
endif()
