# The closed loop of Sec. V on Boost.Odeint: plant, scenario, outputs, one-state report.
skateproof_layer(sim SOURCES plant.cpp scenario.cpp closed_loop.cpp output.cpp report.cpp
                 DEPS skateproof::control skateproof::reference skateproof::model skateproof::io
                      Boost::boost nlohmann_json::nlohmann_json)
