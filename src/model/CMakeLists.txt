skateproof_layer(model SOURCES params.cpp DEPS tomlplusplus::tomlplusplus)
