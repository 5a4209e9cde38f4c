#!/usr/bin/env bash
# The main job: set up, build the program alone (not the tests: scripts/test.sh builds those),
# and certify the paper's parameter set (Sec. V).
set -euo pipefail
cd "$(dirname "$0")/.."
SKATEPROOF_TARGETS=skateproof bash scripts/setup.sh build
exec ./build/src/skateproof/cli/skateproof certify data/params/paper-section5.toml
