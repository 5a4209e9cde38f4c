# Validated (interval Taylor, Lohner QR) integration: header templates on the vector field
# (lohner.hpp), the closed loop of the Appendix through it (closed_loop.cpp), and what a
# campaign reads off its steps (tail.cpp).
skateproof_layer(validated SOURCES closed_loop.cpp tail.cpp DEPS skateproof::sim skateproof::scalar Eigen3::Eigen)
