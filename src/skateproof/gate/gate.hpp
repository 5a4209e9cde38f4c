#pragma once
/// The CI gate (`skateproof check`): per parameter set, verify its committed certificate
/// (proofs/certificates/<stem>.cert for data/params/<stem>.toml) with the independent checker
/// when it is current, else certify now; then the certified L = min |det H̄_g| (19) must
/// reach the file's [gate] min_margin.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace skateproof::gate {

struct Outcome {
  std::string file;
  int code = 0;         // DESIGN.md: 0 pass, 1 fail, 2 bad input, 3 undecided
  std::string message;  // one line
  double seconds = 0;
  /// With [gate] appendix = "proven": the proven upper bound of κ|ε5| (the small-gain
  /// condition of the Appendix is κ|ε5| < 1), when one was found.
  std::optional<double> kappa_eps5_upper;
};

/// certify's budgets per case where the gate certifies (its defaults, and `check --max-boxes
/// --max-seconds`): a set the budget leaves undecided is UNDECIDED (exit 3), never passed.
struct Budget {
  std::uint64_t max_boxes = 5'000'000;
  double max_seconds = 120;
};

/// Judges one parameter file; cert_dir (empty: proofs/certificates beside data/params)
/// holds the certificates; certify_only ignores them. With [gate] appendix = "proven" in the
/// file, the set must also lie in the proven Appendix regime κ|ε5| < 1 for the bounds reference
/// `reference` (empty: the file's [gate] reference): re-verified from the current
/// certificate's records when they answer that reference, else computed now (bounds).
Outcome check_one(const std::string& file, const std::string& cert_dir, bool certify_only,
                  const std::string& reference = {}, const Budget& budget = {});

/// The exit code of a whole run: bad input takes precedence (the gate cannot judge that
/// file), then a failure, then an undecided set.
int exit_code(const std::vector<Outcome>& outs);

}  // namespace skateproof::gate
