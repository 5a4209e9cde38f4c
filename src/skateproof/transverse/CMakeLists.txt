skateproof_layer(transverse SOURCES instantiate.cpp DEPS skateproof::lie skateproof::scalar)
