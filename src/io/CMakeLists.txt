skateproof_layer(io SOURCES coq_export.cpp grid.cpp table_io.cpp DEPS skateproof::model skateproof::transverse)
target_sources(skateproof_io PRIVATE bounds.cpp)
target_link_libraries(skateproof_io PUBLIC skateproof::scalar skateproof::reference nlohmann_json::nlohmann_json)
