# The CI gate: committed certificates re-verified by the independent checker, or certify now.
skateproof_layer(gate SOURCES gate.cpp
                 DEPS skateproof::certify skateproof::checker skateproof::model skateproof::io)
