skateproof_layer(lie DEPS skateproof::scalar Eigen3::Eigen)
