# Validated (interval Taylor, Lohner QR) integration: header templates on the vector field.
skateproof_layer(validated DEPS skateproof::scalar Eigen3::Eigen)
