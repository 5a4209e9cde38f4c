skateproof_layer(control SOURCES bounds_file.cpp controller.cpp controller_file.cpp
                 DEPS skateproof::transverse skateproof::reference skateproof::model skateproof::io
                      tomlplusplus::tomlplusplus Eigen3::Eigen)
