# The CI gate: committed certificates re-verified by the independent checker, or certify now;
# the Appendix regime gate (bounds) for sets that ask for it.
skateproof_layer(gate SOURCES gate.cpp
                 DEPS skateproof::certify skateproof::appendix skateproof::control skateproof::checker skateproof::model
                      skateproof::io)
