skateproof_layer(io SOURCES coq_export.cpp DEPS skateproof::model skateproof::transverse)
