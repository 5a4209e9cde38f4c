# Validated (interval Taylor, Lohner QR) integration: header templates on the vector field
# (lohner.hpp), the closed loop of the Appendix through it (closed_loop.cpp), what a
# campaign reads off its steps (tail.cpp), and the band simulate --validated writes (band.cpp).
skateproof_layer(validated SOURCES closed_loop.cpp tail.cpp band.cpp DEPS skateproof::sim skateproof::io skateproof::scalar Eigen3::Eigen)
