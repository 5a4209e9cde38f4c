# File formats and files, knowing no type of the paper: TOML checks, whole-file reads and
# atomic writes, hashes, exact hex floats, outward decimal spelling of bounds, running
# gnuplot without a shell. Every layer may use it; it uses no other layer.
skateproof_layer(io SOURCES toml_check.cpp files.cpp decimal.cpp process.cpp junit.cpp
                 DEPS tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json PkgConfig::MPFR PkgConfig::GMP)
