#pragma once
/// The certified search for ε (docs/design.md). The suprema of the Appendix bounds, the margin L
/// and transversality depend on ε1..ε4 only; ε5 and ε6 enter the limsup |g~| through |ε5|
/// (κ|ε5|, X4) and X5 alone, and the bound is nondecreasing in |ε5| and in |ε6| (docs/design.md,
/// "Why the search is cheap"). So the search refines a lattice over the box of ε1..ε4 (one
/// `bounds` computation per lattice point, after Theorem transverse_iff_region), and for each
/// point chooses (ε5, ε6) on the cheapest feasible curve by a 1-D scan of the closed-form bound.
/// Box budgets only: the result does not depend on the thread count or the timing.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/design/spec.hpp"

namespace skateproof::design {

/// A lattice point of the ε1..ε4 box: k[i] / N of the way from lo to hi on a searched axis
/// (N = (grid − 1) 2^rounds), 0 on a fixed one.
using Lattice = std::array<std::uint32_t, 4>;

enum class Status {
  kNotTransverse,    // outside the region (Theorem transverse_iff_region): no branch and bound
  kRegionUndecided,  // the theorem's interval test is not decisive (or an eps may be 0)
  kNotCertified,     // certify did not certify hypothesis 1 (undecided within its budget)
  kInfeasible,       // certified, but a constraint fails for every (eps5, eps6) tried
  kFeasible,
  kInterrupted,  // not evaluated: the run was stopped (a signal)
};
const char* to_string(Status s);

struct Point {
  Lattice k{};
  std::array<double, 6> eps{};
  Status status = Status::kNotTransverse;
  std::string reason;     // why not feasible; for a feasible point the constraints that bind
  double margin = 0;      // L: |det H_g_bar| >= this (lower)
  double limsup_g = 0;    // |g~| limsup <= this (upper)
  double limsup_z_g = 0;  // upper
  double kappa = 0;       // upper
  double kappa_eps5 = 0;  // upper
  double inv_Hg = 0;      // sup ||H_g_bar^-1|| <= this
  double f_g = 0;         // sup |f_g| <= this
  double det_Hxi = 0;     // |eps5 eps6| / 2 >= this (lower)
  std::uint64_t boxes = 0;
};

/// ε1..ε4 of a lattice point.
std::array<double, 4> eps_at(const Spec& s, const Lattice& k);

/// Evaluates one lattice point: the region theorem, then certify and bounds, then the choice
/// of (ε5, ε6) (with_eps56 over a scan of ε5).
Point evaluate(const Spec& s, const Lattice& k);

/// A front point certified again from scratch at its six ε, as `bounds` does (the partitions
/// kept for the certificate records): the point's numbers are this run's. `point.status` is
/// kInfeasible (with the reason) if the run does not confirm every constraint.
struct Recertified {
  Point point;
  bounds::CertifiedBounds bounds;
};
Recertified recertify(const Spec& s, const Point& p);

/// The limsup |g~| and κ|ε5| of `r` (computed at any ε5, ε6) with (ε5, ε6) replaced, as
/// bounds::compute derives them (the suprema are those of ε1..ε4).
bounds::BoundsResult with_eps56(const bounds::BoundsResult& r, double eps5, double eps6);

/// A point as one MPI result message (io/wire.hpp: exact bits), and back.
std::string to_wire(const Point& p);
Point point_from_wire(const std::string& w);

/// The points evaluated at once (in parallel); the same order as `ks`.
using BatchEvaluate = std::function<std::vector<Point>(const std::vector<Lattice>&)>;

/// evaluate() over `ks` on oneTBB, into a vector indexed by point; once *cancel is true the
/// points not started are kInterrupted.
std::vector<Point> evaluate_parallel(const Spec& s, const std::vector<Lattice>& ks,
                                     const std::atomic<bool>* cancel = nullptr);

/// Indices of the non-dominated feasible points (objectives of the spec), ordered by margin
/// descending; of equal points the first by lattice order.
std::vector<std::size_t> pareto_front(const Spec& s, const std::vector<Point>& pts);

struct SearchResult {
  std::vector<Point> points;       // every point evaluated, round by round, each round sorted
  std::vector<int> round_of;       // round of each point
  std::vector<std::size_t> front;  // indices into points
};

/// Round 0: the grid^d lattice points; round r: the axis neighbours at step 2^(rounds − r)
/// of every front point not yet evaluated. `progress(round, points so far)` after each round.
SearchResult search(const Spec& s, const BatchEvaluate& eval,
                    const std::function<void(int, std::size_t)>& progress = {});

/// The parameter file of a point (TOML, docs/formats.md) with [gate] appendix = "proven",
/// reference = `reference` (as written) and min_margin.
std::string params_text(const Spec& s, const Point& p, const std::string& reference,
                        const std::string& comment);

}  // namespace skateproof::design
