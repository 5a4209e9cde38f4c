#pragma once
/// Monte-Carlo campaigns against the Appendix bounds.
///
/// A campaign (data/campaigns/*.toml, format in data/campaigns/README.md) draws N closed-loop
/// runs of the nominal model (10) (with optional friction and saturation) from random initial
/// conditions and random piecewise-constant references u_r of a stated class, and measures,
/// over a tail window [t1, t_end] after the last switch, each bounded quantity of the Appendix:
///   |x̃4|, |x̃5| (49'), |z_g| (§8), |g̃| ≤ |z_g| + sup|f_g| (15).
/// The predicted bounds come from the rigorous `bounds` code (appendix/bounds.hpp) for the
/// campaign's parameter set and reference class, in their finite-window form
/// (proofs/appendix-bounds.md §8), checked at every sample of the window. They are *claimed*
/// (a violation is exit 1) only for the nominal plant without friction or saturation, and
/// |z_g|, |g̃| only in the proven regime.
///
/// Reproducibility: run i uses the seed SplitMix64(SplitMix64(seed) + i) in a
/// std::mt19937_64 (whose output sequence the standard fixes), and uniforms built from its raw
/// 64-bit output (never std::uniform_real_distribution, whose output is library-specific), so
/// each run's record is bit-identical for any thread count and any shard split.
#include "skateproof/campaign/draw.hpp"
#include "skateproof/campaign/execute.hpp"
#include "skateproof/campaign/outputs.hpp"
#include "skateproof/campaign/predict.hpp"
#include "skateproof/campaign/records.hpp"
#include "skateproof/campaign/run.hpp"
#include "skateproof/campaign/spec.hpp"
#include "skateproof/campaign/summary.hpp"
#include "skateproof/campaign/validated.hpp"
