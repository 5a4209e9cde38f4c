# Monte-Carlo campaigns against the Appendix bounds, one file per concern: the campaign file
# (spec), predicted bounds (predict), drawing a run (draw), running it (run), the runs.rec
# format and merging (records), statistics (summary), result files (outputs), execution on
# oneTBB (execute), verdicts from the validated integrator's enclosures (validated).
# campaign.hpp includes them all.
skateproof_layer(campaign
  SOURCES spec.cpp predict.cpp draw.cpp run.cpp records.cpp summary.cpp outputs.cpp execute.cpp
          validated.cpp
  DEPS skateproof::sim skateproof::validated skateproof::appendix skateproof::certify skateproof::io TBB::tbb
       nlohmann_json::nlohmann_json)
