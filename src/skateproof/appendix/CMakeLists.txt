# The Appendix's constants and predicted limsups, in interval arithmetic.
skateproof_layer(appendix SOURCES bounds.cpp domain.cpp suprema.cpp
                 DEPS skateproof::bnb skateproof::certify skateproof::control skateproof::scalar skateproof::model
                      skateproof::io)
