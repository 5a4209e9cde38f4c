#pragma once
// Must be refused: certify/ sits below sim/ in the layer order.
#include "skateproof/sim/closed_loop.hpp"
