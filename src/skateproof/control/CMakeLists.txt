skateproof_layer(control SOURCES controller.cpp
                 DEPS skateproof::transverse skateproof::reference skateproof::model Eigen3::Eigen)
