skateproof_layer(lie DEPS Eigen3::Eigen)
