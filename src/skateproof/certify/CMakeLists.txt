# Branch and bound (engine.hpp), certify, certificates, tables over grids, the paving of a
# parameter slice (map).
skateproof_layer(certify SOURCES certify.cpp certificate.cpp table.cpp paving.cpp
                 DEPS skateproof::transverse skateproof::scalar skateproof::model skateproof::io
                      TBB::tbb nlohmann_json::nlohmann_json)
