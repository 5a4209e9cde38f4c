#pragma once
/// `skateproof export-coq`: a Coq development (Coq 8.16, Coq.Interval 4.6, Coquelicot 3.2)
/// proving, for each case (μ, sign) of a parameter set, "∀ α1, α2 ∈ [0, 2π], η̄ ∈ [lo, hi]:
/// det H̄_g ≥ L" (or ≤ −L), with det H̄_g written from (35)–(37), (18)–(19), and
/// det H_ξ(β) = ε5ε6/2 (39). Layout and method: proofs/README.md, "Kernel-checked in Coq".
#include <map>
#include <string>
#include <vector>

#include "skateproof/model/params.hpp"

namespace skateproof {

/// L = mantissa / 10^exp10, a decimal rational emitted exactly.
struct CoqBound {
  long long mantissa = 0;
  int exp10 = 0;
  double value() const;
};

/// One case: μ, ε-sign (+1: (ε1, ε3) as in the file; −1: negated), the sign of det H̄_g,
/// the bound L, and the pieces: a uniform 2^level1 × 2^level2 dyadic grid of T² (per η̄ end).
struct CoqCase {
  int mu = 0;
  int eps_sign = 1;
  int det_sign = 1;
  CoqBound L;
  int level1 = 2, level2 = 2;
};

/// Rounds x > 0 down to `digits` significant decimal digits.
CoqBound coq_round_down(double x, int digits);

/// Cases from sampling det H̄_g (double, a 256² grid at both ends of η̄, never a proof: Coq
/// decides): L = margin × sampled min |det|, rounded down to 3 digits. Throws InputError when
/// det H̄_g changes sign on the samples (then no transversality theorem exists to export).
std::vector<CoqCase> coq_cases_sampled(const model::Params& p, int level, double margin);

/// Cases from a certificate (proofs/FORMAT.md): its det_sign and L (× margin, rounded down to
/// 3 digits), its partition projected on α and coarsened to a uniform grid of level
/// ≤ max_level. Throws InputError when unreadable or made for another parameter file: other
/// ε1..ε6 or η̄ range, another μ list or sign switch, or cases that are not exactly the file's
/// (transverse::cases, in order: none missing, none extra, none repeated).
std::vector<CoqCase> coq_cases_from_certificate(const model::Params& p,
                                                const std::string& params_text,
                                                const std::string& cert_path, int max_level,
                                                double margin);

/// The development: file name → content (Skateproof.v, Params.v, Hxi.v, one .v per case,
/// All.v, _CoqProject, README.md). `set_name` is the parameter file's stem.
std::map<std::string, std::string> coq_development(const model::Params& p,
                                                   const std::string& params_text,
                                                   const std::string& set_name,
                                                   const std::vector<CoqCase>& cases);

/// Writes the files into dir (created if missing); throws InputError on I/O failure.
void write_coq_development(const std::string& dir, const std::map<std::string, std::string>& files);

}  // namespace skateproof
