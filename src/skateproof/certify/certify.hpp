#pragma once
/// `certify`: hypotheses 1 and 2 of Prop. 4.1 for a parameter set, per case (μ, sign of
/// (ε1, ε3)): a proven sign and lower bound L of |det H̄_g| over T² × [η_lo, η_hi], or a
/// verified witness of a sign change; det H_ξ; optionally max |det H̄_g|. The Appendix suprema
/// over the same domain are appendix/domain.hpp's (one home with `bounds`).
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "skateproof/bnb/cells.hpp"
#include "skateproof/certify/certificate.hpp"
#include "skateproof/certify/region.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::certify {

enum class Verdict { kCertified, kViolated, kUndecided };
const char* to_string(Verdict v);

struct CertifyOptions {
  double tolerance = 0.01;              // wanted relative gap (U − L)/U on min |det H̄_g|
  std::uint64_t max_boxes = 5'000'000;  // per case
  double max_seconds = 120;             // per case
  bnb::Form form = bnb::Form::kBest;
  bool max_det = false;  // also prove an upper bound of max |det H̄_g| (the top of det's range)
  int threads = 0;       // 0: oneTBB's default
  /// Search max |det H̄_g| with symmetries S and M (transverse/symmetry.hpp) where they apply;
  /// false searches every case over the whole torus (tests compare the two).
  bool use_symmetry = true;
  /// Called after each case with (cases done, cases in all), from worker threads.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct Witness {
  std::array<double, 3> positive, negative;  // (α1, α2, η̄) with det > 0 resp. < 0, proven
};

/// Why an undecided case's search stopped.
enum class UndecidedCause { kBoxBudget, kTimeBudget, kDepthLimit, kNegativeOnly, kTolerance };

/// An undecided case: the cause, the budget that stopped it and what is known besides. The
/// caller words it (undecided_reason), naming its own budget options.
struct Undecided {
  UndecidedCause cause = UndecidedCause::kTolerance;
  std::uint64_t max_boxes = 0;  // kBoxBudget: the budget per case
  double max_seconds = 0;       // kTimeBudget: the budget per case
  /// sign·det H̄_g > 0 proven on every box (scaled), but the margin L underflows binary64.
  bool margin_underflows = false;
  /// |det H̄_g| ≤ U < DBL_MIN at a point: enclosures cannot separate det from 0 there.
  bool det_underflows = false;
  bool det_overflows = false;  // the enclosures of det H̄_g overflow binary64 at these ε
  RegionVerdict region = RegionVerdict::kUndecided;  // the exact region's verdict (region.hpp)
};

struct CaseResult {
  int mu = 0;
  int eps_sign = 1;  // +1: (ε1, ε3) of the file; −1: (−ε1, −ε3)
  Verdict verdict = Verdict::kUndecided;
  int sign = 0;              // proven sign of det H̄_g when certified, else 0
  double min_abs_lower = 0;  // proven: |det H̄_g| ≥ this on the domain (certified only)
  double min_abs_upper = 0;  // smallest |det H̄_g| proven at a point: upper end of |enclosure| there
                             // (0 when violated: det changes sign, so it vanishes)
  std::array<double, 3> U_point{};
  double max_abs_upper = 0;  // proven: |det H̄_g| ≤ this (certified, with max_det)
  std::optional<Witness> witness;
  std::uint64_t boxes = 0;
  std::uint64_t remaining_boxes = 0;  // undecided: boxes not yet proven
  std::uint64_t depth_limited = 0;    // undecided: of those, boxes at the depth limit
  Undecided undecided;                // undecided: why the search stopped, and what is known
  double seconds = 0;
  bnb::Stop stop = bnb::Stop::kBoxBudget;  // why the branch and bound stopped
  std::vector<bnb::Leaf<3>> leaves;        // the partition, with proven bounds on sign·det
  // Whether max_abs_upper is case (μ, +)'s, equal to this (μ, −) case's by symmetry S
  // (transverse/symmetry.hpp), rather than searched for this case.
  bool max_det_by_symmetry = false;
};

struct CertifyResult {
  Verdict verdict = Verdict::kUndecided;
  std::vector<CaseResult> cases;
  /// Hypothesis 2: det H_ξ(β) = ε5ε6/2 for every β (Lemma det_H_xi_const, coq/Skateproof.v):
  /// its enclosure (outward; [0, 2^-1074] where the product underflows) and its proven sign,
  /// sgn ε5 · sgn ε6 (0 only when ε5ε6 = 0: then the hypothesis fails).
  double det_Hxi_lower = 0, det_Hxi_upper = 0;
  int det_Hxi_sign = 0;
  /// Cross-check: the enclosure of the formula code's det H_ξ over T (a budgeted search), and
  /// whether it meets the identity's (always, or certify throws: a bug, never a verdict).
  double det_Hxi_search_lower = 0, det_Hxi_search_upper = 0;
  bool det_Hxi_contains_half_eps5_eps6 = false;
  bool condition_38 = false;
  bool max_det = false;  // whether max_abs_upper was computed (every case certified)
  std::uint64_t boxes = 0;
  double seconds = 0;
};

/// Runs every case of the parameter set (in parallel; the result does not depend on the
/// thread count unless a seconds budget stops a case). Refuses (throws std::runtime_error)
/// when directed rounding does not work on this machine.
CertifyResult certify(const model::Params& params, const CertifyOptions& options);

/// What a caller calls the per-case budgets (CertifyOptions::max_boxes, max_seconds), e.g.
/// the command line's flags, for undecided_reason.
struct BudgetNames {
  std::string max_boxes, max_seconds;
};

/// One line: why the undecided case `c` stopped and what is known, the budget that stopped it
/// named as `names` says (the JSON and text outputs' `undecided_reason`).
std::string undecided_reason(const CaseResult& c, const BudgetNames& names);

/// The certificate cases (certify/certificate.hpp) of a certified result: the partition of
/// each case (α cells, each with the whole η̄ range) with its proven bounds, each weakened by
/// the relative `slack` (rounded down, so still proven) so that the independent checker, a
/// different enclosure in a different arithmetic, can confirm every box (it confirms bounds
/// within 1e-10 of a box's true minimum); L is the minimum of the bounds.
std::vector<skateproof::CaseCertificate> certificate_cases(const CertifyResult& r, double slack);

/// Exit code of DESIGN.md: 0 certified, 1 violated, 3 undecided.
int exit_code(Verdict v);

}  // namespace skateproof::certify
