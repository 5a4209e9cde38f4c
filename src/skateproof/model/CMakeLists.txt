skateproof_layer(model SOURCES params.cpp grid.cpp DEPS skateproof::io tomlplusplus::tomlplusplus)
