skateproof_layer(reference SOURCES reference.cpp
                 DEPS skateproof::lie skateproof::model skateproof::io tomlplusplus::tomlplusplus)
