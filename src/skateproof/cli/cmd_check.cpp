// `skateproof check PARAMS... [--junit FILE]`: the CI gate (issue 8).
// Per parameter set: when its committed certificate (proofs/certificates/<stem>.cert for
// data/params/<stem>.toml) exists and was made from this very file (FNV-1a 64 of its bytes),
// the independent checker verifies it; otherwise the set is certified now. Then the
// certified L = min |det H̄_g| (19) must reach the file's [gate] min_margin.
// Exit: 0 all pass, 1 some set violated (or below its margin, or its certificate is invalid),
// 3 some set undecided, 2 bad input (takes precedence: the gate cannot judge that file).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "skateproof/certify/certificate.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/cli/command.hpp"

namespace {

using namespace skateproof;
namespace fs = std::filesystem;

std::string g(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

std::string point(const std::array<double, 3>& p) {
  return "(alpha1, alpha2, eta_bar) = (" + g(p[0]) + ", " + g(p[1]) + ", " + g(p[2]) + ")";
}

bool read_text(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream os;
  os << in.rdbuf();
  out = os.str();
  return static_cast<bool>(in) || in.eof();
}

// proofs/certificates/<stem>.cert beside data/params/<stem>.toml, or in --certificates DIR.
std::string certificate_for(const std::string& params_path, const std::string& dir) {
  const fs::path p(params_path);
  if (!dir.empty()) return (fs::path(dir) / (p.stem().string() + ".cert")).string();
  const fs::path parent = fs::absolute(p).parent_path();
  if (parent.filename() != "params" || parent.parent_path().filename() != "data") return {};
  return (parent.parent_path().parent_path() / "proofs" / "certificates" /
          (p.stem().string() + ".cert"))
      .string();
}

// The certificate's recorded params_file_fnv1a64 (proofs/FORMAT.md, line 3), or 0.
std::uint64_t recorded_file_hash(const std::string& cert_text) {
  std::istringstream in(cert_text);
  std::string line;
  for (int i = 0; i < 8 && std::getline(in, line); ++i) {
    const std::string key = "params_file_fnv1a64 ";
    if (line.rfind(key, 0) == 0) {
      try {
        return std::stoull(line.substr(key.size()), nullptr, 16);
      } catch (const std::exception&) {
        return 0;
      }
    }
  }
  return 0;
}

struct Outcome {
  std::string file;
  int code = 0;         // 0 pass, 1 fail, 2 bad input, 3 undecided
  std::string message;  // one line
  double seconds = 0;
};

Outcome check_one(const std::string& file, const std::string& cert_dir, bool certify_only) {
  Outcome out{file, 0, {}, 0};
  const auto t0 = std::chrono::steady_clock::now();
  auto done = [&](int code, std::string msg) {
    out.code = code;
    out.message = std::move(msg);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  Params p;
  try {
    p = load_params(file);
  } catch (const InputError& e) {
    return done(2, e.what());
  }
  const std::string margin =
      p.min_margin > 0 ? " (min_margin " + g(p.min_margin) + ")" : std::string();

  // A current committed certificate: verify it independently.
  const std::string cert = certify_only ? std::string() : certificate_for(file, cert_dir);
  std::string cert_text, params_text, note;
  const bool have_cert = !cert.empty() && fs::is_regular_file(cert) && read_text(cert, cert_text);
  const bool current = have_cert && read_text(file, params_text) &&
                       recorded_file_hash(cert_text) == certificate_fnv1a64(params_text);
  if (have_cert && !current) note = "; certificate " + cert + " is stale (made from another file)";
  if (current) {
    checker::VerifyOptions vo;
    vo.params_file = file;
    const auto rep = checker::verify_certificate_text(cert_text, vo);
    if (rep.exit_code != 0)
      return done(1, file + ": FAIL: committed certificate " + cert + " is invalid: " + rep.reason);
    if (rep.L < p.min_margin)
      return done(1, file + ": FAIL: certified margin |det H_g_bar| >= " + g(rep.L) +
                         " is below min_margin " + g(p.min_margin) + " (certificate " + cert + ")");
    return done(0, file + ": ok: certificate " + cert + " verified, " +
                       std::to_string(rep.cases) + " cases, |det H_g_bar| >= " + g(rep.L) + margin);
  }

  certify::CertifyOptions co;
  co.constants = false;
  const certify::CertifyResult r = certify::certify(p, co);
  const auto& t = p.transverse;
  double L = 1e300;
  for (const auto& c : r.cases) {
    const std::string cs = "case mu=" + std::to_string(c.mu) + " (eps1, eps3) = (" +
                           g(c.eps_sign * t.eps1) + ", " + g(c.eps_sign * t.eps3) + ")";
    if (c.verdict == certify::Verdict::kViolated && c.witness)
      return done(1, file + ": FAIL: transversality violated (19), " + cs +
                         ": det H_g_bar > 0 at " + point(c.witness->positive) + ", < 0 at " +
                         point(c.witness->negative));
    if (c.verdict == certify::Verdict::kUndecided)
      return done(3, file + ": UNDECIDED: " + cs + " not decided within the budget (" +
                         std::to_string(c.remaining_boxes) + " boxes unresolved)");
    if (c.L < L) L = c.L;
    if (c.L < p.min_margin)
      return done(1, file + ": FAIL: " + cs + ": certified margin |det H_g_bar| >= " + g(c.L) +
                         " is below min_margin " + g(p.min_margin) + " (smallest |det| found " +
                         g(c.U) + " at " + point(c.U_point) + ")");
  }
  if (!r.det_Hxi_contains_half_eps5_eps6 || r.det_Hxi_lower <= 0)
    return done(1, file + ": FAIL: det H_xi is not proven equal to eps5 eps6 / 2 > 0");
  return done(0, file + ": ok: certified now (" + std::to_string(r.cases.size()) +
                     " cases), |det H_g_bar| >= " + g(L) + margin + note);
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// JUnit XML: one testsuite, one testcase per parameter set; written atomically.
void write_junit(const std::string& path, const std::vector<Outcome>& outs) {
  int failures = 0, errors = 0, skipped = 0;
  double total = 0;
  for (const auto& o : outs) {
    failures += o.code == 1;
    errors += o.code == 2;
    skipped += o.code == 3;
    total += o.seconds;
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites>\n<testsuite name=\"skateproof check\" tests=\"" << outs.size()
    << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\"" << skipped
    << "\" time=\"" << g(total) << "\">\n";
  for (const auto& o : outs) {
    x << "  <testcase classname=\"skateproof.check\" name=\"" << xml_escape(o.file)
      << "\" time=\"" << g(o.seconds) << "\"";
    const std::string m = xml_escape(o.message);
    if (o.code == 0) {
      x << "><system-out>" << m << "</system-out></testcase>\n";
    } else {
      const char* tag = o.code == 1 ? "failure" : o.code == 2 ? "error" : "skipped";
      x << ">\n    <" << tag << " message=\"" << m << "\"/>\n  </testcase>\n";
    }
  }
  x << "</testsuite>\n</testsuites>\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << x.str();
    if (!f) throw InputError(path + ": (file): cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw InputError(path + ": (file): cannot write: " + ec.message());
}

}  // namespace

void register_check(CLI::App& app) {
  struct Opts {
    std::vector<std::string> files;
    std::string junit, cert_dir;
    bool certify_only = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "check", "CI gate: verify each set's committed certificate if current, else certify; "
               "fail on a violation or a margin below [gate] min_margin");
  sub->add_option("PARAMS", o->files, "parameter sets (TOML, DESIGN.md)")->required();
  sub->add_option("--junit", o->junit, "also write a JUnit XML report to this file");
  sub->add_option("--certificates", o->cert_dir,
                  "look for <stem>.cert here (default: proofs/certificates beside data/params)");
  sub->add_flag("--certify", o->certify_only, "ignore committed certificates; certify every set");
  skateproof::cli::on_run(sub, [o]() -> int {
    std::vector<Outcome> outs;
    for (const auto& f : o->files) {
      outs.push_back(check_one(f, o->cert_dir, o->certify_only));
      (outs.back().code == 0 ? std::cout : std::cerr) << outs.back().message << "\n";
    }
    if (!o->junit.empty()) write_junit(o->junit, outs);
    bool bad = false, fail = false, undecided = false;
    for (const auto& x : outs) {
      bad = bad || x.code == 2;
      fail = fail || x.code == 1;
      undecided = undecided || x.code == 3;
    }
    return bad ? 2 : fail ? 1 : undecided ? 3 : 0;
  });
}
