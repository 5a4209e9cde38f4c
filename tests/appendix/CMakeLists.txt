# bounds_test runs certify and the suprema of the sharp bounds (about 20 s of CPU: slow).
skateproof_test(bounds_test SOURCES bounds_test.cpp ${PROJECT_SOURCE_DIR}/src/skateproof/cli/bounds_json.cpp
                LIBS skateproof::appendix skateproof::model nlohmann_json::nlohmann_json
                LABELS "appendix;slow")
skateproof_test(coupling_test SOURCES coupling_test.cpp LIBS skateproof::appendix skateproof::control
                LABELS appendix)
# certify's constants over its domain, against the bounds route (about 10 s of CPU).
skateproof_test(domain_test SOURCES domain_test.cpp LIBS skateproof::appendix skateproof::model cli_json
                LABELS appendix)
