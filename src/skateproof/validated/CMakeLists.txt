# Validated (interval Taylor, Lohner QR) integration: header templates on the vector field
# (lohner.hpp), and the closed loop of the Appendix through it (closed_loop.cpp).
skateproof_layer(validated SOURCES closed_loop.cpp DEPS skateproof::sim skateproof::scalar Eigen3::Eigen)
