skateproof_layer(certify SOURCES certify.cpp certificate.cpp
                 DEPS skateproof::transverse skateproof::scalar skateproof::model TBB::tbb
                      nlohmann_json::nlohmann_json)
