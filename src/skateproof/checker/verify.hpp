#pragma once
/// The independent certificate checker: `skateproof verify-certificate FILE`.
#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "skateproof/checker/limsups.hpp"
#include "skateproof/checker/reader.hpp"

namespace skateproof::checker {

struct VerifyOptions {
  // Optional: the parameter file the certificate must be about. Its values (read by the
  // checker itself) must equal the certificate's bit for bit, and give the cases and the η̄
  // domain the boxes must cover; its FNV-1a 64 is only a staleness note.
  std::string params_file;
  // Optional: the bounds reference (and the controller it names) the Appendix records must be
  // about. Read by the checker itself (reference_values.hpp): the `question` line must equal
  // its class, range and gains bit for bit.
  std::string reference_file;
  int max_depth = 40;                  // bisections in α allowed inside one box
  std::size_t max_evaluations = 4096;  // face evaluations (α box, η̄ end) per certificate box
  unsigned threads = 0;                // 0: oneTBB default; 1: serial
  /// Evaluations in all, det and constant boxes together: past it the check stops, exit 3
  /// ("budget"). The paper's certificate takes about 1.6e5.
  std::size_t max_total_evaluations = std::size_t{1} << 24;
};

struct VerifyReport {
  int exit_code = 2;   // 0 valid, 1 invalid, 2 unreadable / bad input, 3 budget reached
  std::string reason;  // first failure, one line (empty when valid)
  std::size_t cases = 0, boxes = 0, evaluations = 0, bisected_boxes = 0;
  double L = 0;  // the certified min |det H̄_g| over all cases (when valid)
  std::size_t bytes = 0;
  double min_margin = 0;  // [gate] min_margin of the parameter file (else the certificate's)
  std::string note;       // the file hash differs while the values agree (stale hint), else empty
  std::size_t constants = 0;  // Appendix constant records re-verified (docs/certificate.md)
  /// Per ConstantKind (reader.hpp): how many records, and the largest `upper` (when valid).
  struct KindSummary {
    std::size_t records = 0;
    double upper = 0;
  };
  std::array<KindSummary, kConstantKinds> kinds{};
  const KindSummary& of(ConstantKind k) const { return kinds[static_cast<std::size_t>(k)]; }
  // The same counts as boxes, evaluations and bisected_boxes, for the constant records' boxes.
  std::size_t constant_boxes = 0, constant_evaluations = 0, constant_bisected = 0;
  /// With constant records: the question they answer, whether it was bound to a bounds
  /// reference (VerifyOptions::reference_file), and the regime and limsups the checker
  /// recomputes from the re-verified suprema (limsups.hpp).
  Question question;
  bool reference_bound = false;
  Limsups limsups;
};

/// Checks a certificate given as text, in the order: syntax, parameter hashes, cases,
/// coverage, order, claimed minima, then every box's bound (closed form of det H̄_g,
/// det_closed.hpp: the costly step, in parallel;
/// the reported failure is the first in file order regardless of threads), then the Appendix
/// constant records, box by box (kappa.hpp).
VerifyReport verify_certificate_text(const std::string& text, const VerifyOptions& options);

/// The first value of the question `q` (a certificate's) that differs, bit for bit, from the
/// bounds reference's `f` (read_reference_values), as one line naming the key; or none.
std::optional<std::string> question_differs(const Question& q, const Question& f,
                                            const std::string& file);

/// Reads FILE (exit 2 when unreadable) and checks it.
VerifyReport verify_certificate_file(const std::string& path, const VerifyOptions& options);

}  // namespace skateproof::checker
