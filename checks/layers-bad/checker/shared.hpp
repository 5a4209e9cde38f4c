#pragma once
// Must be refused: the checker shares no code with the formulas it re-checks.
#include "skateproof/transverse/first_subsystem.hpp"
