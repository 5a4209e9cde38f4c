#include "skateproof/checker/reader.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace skateproof::checker {

const char* constant_kind_name(ConstantKind k) {
  switch (k) {
    case ConstantKind::kKappa24:
      return "kappa24";
    case ConstantKind::kInvHg:
      return "inv_hg";
    case ConstantKind::kFg:
      return "f_g";
    case ConstantKind::kX4:
      return "x4_star";
    case ConstantKind::kDfDeta:
      return "dfg_deta";
    case ConstantKind::kF12:
      return "f12";
    case ConstantKind::kSigma1:
      return "sigma1";
    case ConstantKind::kQ0:
      return "q0";
    case ConstantKind::kBeta1:
      return "beta1";
    case ConstantKind::kBeta0:
      return "beta0";
    case ConstantKind::kKappa22:
      return "kappa22";
    case ConstantKind::kRho22:
      return "rho22";
  }
  return "?";
}
namespace {

const char* const kMagic = "skateproof-certificate";

class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}

  // Next line without its '\n'; a final line lacking '\n' means the file was cut.
  std::string_view next(const char* expected) {
    if (pos_ >= text_.size()) fail("truncated: expected " + std::string(expected));
    const std::size_t nl = text_.find('\n', pos_);
    if (nl == std::string_view::npos) {
      ++line_;
      fail("truncated: line does not end with a newline");
    }
    std::string_view l = text_.substr(pos_, nl - pos_);
    pos_ = nl + 1;
    ++line_;
    return l;
  }
  bool at_end() const { return pos_ >= text_.size(); }
  std::size_t line() const { return line_; }
  std::size_t pos() const { return pos_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw FormatError("line " + std::to_string(line_) + ": format: " + what);
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, line_ = 0;
};

// Tokens separated by exactly one space; no leading/trailing space, no empty tokens.
std::vector<std::string_view> split(const Lines& in, std::string_view l) {
  std::vector<std::string_view> t;
  std::size_t a = 0;
  while (true) {
    const std::size_t b = l.find(' ', a);
    const std::string_view tok = l.substr(a, b == std::string_view::npos ? l.size() - a : b - a);
    if (tok.empty()) in.fail("empty token (stray space)");
    for (char c : tok)
      if (static_cast<unsigned char>(c) < 0x21 || static_cast<unsigned char>(c) > 0x7e)
        in.fail("non-printable or non-ASCII character");
    t.push_back(tok);
    if (b == std::string_view::npos) break;
    a = b + 1;
  }
  return t;
}

void expect_count(const Lines& in, const std::vector<std::string_view>& t, std::size_t n,
                  const char* what) {
  if (t.size() != n)
    in.fail(std::string(what) + ": expected " + std::to_string(n) + " fields, got " +
            std::to_string(t.size()));
}

void expect_word(const Lines& in, std::string_view got, std::string_view want) {
  if (got != want) in.fail("expected '" + std::string(want) + "', got '" + std::string(got) + "'");
}

// Canonical %a spelling of a finite double (so each value has exactly one spelling).
double parse_hex(const Lines& in, std::string_view tok, const char* what) {
  const std::string s(tok);
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(x) || hex_double(x) != s)
    in.fail(std::string(what) + ": '" + s + "' is not a canonical finite hex float (%a)");
  return x;
}

std::uint64_t parse_uint(const Lines& in, std::string_view tok, std::uint64_t max,
                         const char* what) {
  if (tok.empty() || tok.size() > 20 || (tok.size() > 1 && tok[0] == '0'))
    in.fail(std::string(what) + ": '" + std::string(tok) + "' is not a canonical decimal integer");
  std::uint64_t v = 0;
  for (char c : tok) {
    if (c < '0' || c > '9')
      in.fail(std::string(what) + ": '" + std::string(tok) + "' is not a decimal integer");
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (v > (max - digit) / 10)
      in.fail(std::string(what) + ": '" + std::string(tok) + "' too large");
    v = v * 10 + digit;
  }
  return v;
}

int parse_sign(const Lines& in, std::string_view tok, const char* what) {
  if (tok == "1") return 1;
  if (tok == "-1") return -1;
  in.fail(std::string(what) + ": expected 1 or -1, got '" + std::string(tok) + "'");
}

std::uint64_t parse_hash(const Lines& in, std::string_view tok) {
  if (tok.size() != 16) in.fail("hash: expected 16 lowercase hex digits");
  std::uint64_t h = 0;
  for (char c : tok) {
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    if (d < 0) in.fail("hash: expected 16 lowercase hex digits");
    h = (h << 4) | static_cast<std::uint64_t>(d);
  }
  return h;
}

// The box count `tok` of record i (`kind`: case or constant), then its box lines
// `l1 l2 l3 k1 k2 k3 bound`; `total` counts the boxes of all records against kMaxBoxes.
void read_boxes(Lines& in, std::size_t text_size, std::string_view tok, const char* kind,
                std::uint64_t i, std::size_t& total, std::vector<Cell>& cells) {
  const std::string what = std::string(kind) + " " + std::to_string(i);
  const std::uint64_t n = parse_uint(in, tok, std::uint64_t{1} << 40, "boxes");
  // A box line has at least 16 bytes: a larger count than the rest of the file can hold
  // means it was cut (and must not drive a huge allocation).
  if (n > (text_size - in.pos()) / 16)
    in.fail("truncated: " + std::string(kind) + " declares " + std::to_string(n) +
            " boxes, more than the rest of the file holds");
  total += static_cast<std::size_t>(n);
  if (total > kMaxBoxes)
    throw TooLarge("line " + std::to_string(in.line()) + ": limit: " + std::to_string(total) +
                   " boxes, more than the " + std::to_string(kMaxBoxes) +
                   " a certificate may have");
  cells.reserve(n);
  for (std::uint64_t b = 0; b < n; ++b) {
    const std::string_view l = in.next("a box line");
    if (l == "end" || l.substr(0, 5) == "case " || l.substr(0, 8) == "constant")
      in.fail(what + " declares " + std::to_string(n) + " boxes but has " + std::to_string(b));
    const auto bt = split(in, l);
    expect_count(in, bt, 7, "box");
    Cell cell;
    cell.line = in.line();
    for (int d = 0; d < 3; ++d)
      cell.level[d] = static_cast<unsigned>(parse_uint(in, bt[d], kMaxLevel, "box level"));
    for (int d = 0; d < 3; ++d)
      cell.index[d] = parse_uint(in, bt[3 + d], (std::uint64_t{1} << kMaxLevel) - 1, "box index");
    cell.bound = parse_hex(in, bt[6], "box bound");
    cells.push_back(cell);
  }
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV offset basis
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;  // FNV prime
  }
  return h;
}

std::string hex_double(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

Certificate parse_certificate(std::string_view text) {
  Certificate c;
  Lines in(text);
  if (text.size() > kMaxCertificateBytes)
    throw TooLarge("(file): limit: " + std::to_string(text.size()) + " bytes, more than the " +
                   std::to_string(kMaxCertificateBytes) + " a certificate may have");
  std::size_t total_boxes = 0;
  {
    const std::size_t nl = text.find('\n');
    const std::string_view first = text.substr(0, nl == std::string_view::npos ? text.size() : nl);
    const std::string magic = std::string(kMagic) + " ";
    if (first.substr(0, magic.size()) != magic)
      throw NotACertificate("(file): not a skateproof certificate (first line must be '" + magic +
                            "1')");
    if (first != magic + "1")
      throw NotACertificate("(file): unsupported certificate version '" +
                            std::string(first.substr(magic.size())) + "' (this checker reads 1)");
  }
  in.next("header");
  {
    const auto t = split(in, in.next("claim"));
    expect_count(in, t, 2, "claim");
    expect_word(in, t[0], "claim");
    expect_word(in, t[1], "det_Hg_bar_bounded_away_from_zero");
  }
  {
    const auto t = split(in, in.next("params_file_fnv1a64"));
    expect_count(in, t, 2, "params_file_fnv1a64");
    expect_word(in, t[0], "params_file_fnv1a64");
    c.params_file_hash = parse_hash(in, t[1]);
  }
  {
    const auto t = split(in, in.next("params_values_fnv1a64"));
    expect_count(in, t, 2, "params_values_fnv1a64");
    expect_word(in, t[0], "params_values_fnv1a64");
    c.params_values_hash = parse_hash(in, t[1]);
  }
  // The `param` lines, in their fixed order; their bytes (with '\n') are hashed.
  const std::size_t params_begin = in.pos();
  auto param = [&](const char* key, std::size_t values) {
    const auto t = split(in, in.next(key));
    expect_word(in, t[0], "param");
    if (t.size() < 2) in.fail("param: missing key");
    expect_word(in, t[1], key);
    if (values && t.size() != values + 2) in.fail(std::string(key) + ": wrong number of values");
    if (!values && t.size() < 3) in.fail(std::string(key) + ": missing values");
    return t;
  };
  auto one_hex = [&](const char* key) { return parse_hex(in, param(key, 1)[2], key); };
  c.m = one_hex("plant.m");
  c.l = one_hex("plant.l");
  c.J = one_hex("plant.J");
  c.Jb = one_hex("plant.Jb");
  const char* eps_keys[6] = {"transverse.eps1", "transverse.eps2", "transverse.eps3",
                             "transverse.eps4", "transverse.eps5", "transverse.eps6"};
  for (int i = 0; i < 6; ++i) c.eps[i] = one_hex(eps_keys[i]);
  {
    const auto t = param("transverse.mu", 0);
    for (std::size_t i = 2; i < t.size(); ++i)
      c.mu.push_back(static_cast<int>(parse_uint(in, t[i], 1, "transverse.mu")));
  }
  c.sign_switch = parse_uint(in, param("transverse.sign_switch", 1)[2], 1, "sign_switch") == 1;
  {
    const auto t = param("domain.eta_bar", 2);
    c.eta_lo = parse_hex(in, t[2], "domain.eta_bar");
    c.eta_hi = parse_hex(in, t[3], "domain.eta_bar");
  }
  c.min_margin = one_hex("gate.min_margin");
  c.values_hash_computed = fnv1a64(text.substr(params_begin, in.pos() - params_begin));
  {
    const auto t = split(in, in.next("domain"));
    expect_count(in, t, 10, "domain");
    const char* words[8] = {"domain", "alpha1", "0", "2pi", "alpha2", "0", "2pi", "eta_bar"};
    for (int i = 0; i < 8; ++i) expect_word(in, t[i], words[i]);
    c.domain_eta_lo = parse_hex(in, t[8], "domain eta_bar");
    c.domain_eta_hi = parse_hex(in, t[9], "domain eta_bar");
  }
  {
    const auto t = split(in, in.next("result"));
    expect_count(in, t, 3, "result");
    expect_word(in, t[0], "result");
    expect_word(in, t[1], "L");
    c.result_L = parse_hex(in, t[2], "result L");
  }
  std::uint64_t ncases = 0;
  {
    const auto t = split(in, in.next("cases"));
    expect_count(in, t, 2, "cases");
    expect_word(in, t[0], "cases");
    ncases = parse_uint(in, t[1], 64, "cases");
  }
  for (std::uint64_t i = 0; i < ncases; ++i) {
    CaseRecord r;
    const auto t = split(in, in.next("case"));
    r.line = in.line();
    expect_count(in, t, 14, "case");
    expect_word(in, t[0], "case");
    if (parse_uint(in, t[1], 64, "case number") != i) in.fail("case number out of sequence");
    expect_word(in, t[2], "mu");
    r.mu = static_cast<int>(parse_uint(in, t[3], 1, "case mu"));
    expect_word(in, t[4], "eps_sign");
    r.eps_sign = parse_sign(in, t[5], "eps_sign");
    expect_word(in, t[6], "det_sign");
    r.det_sign = parse_sign(in, t[7], "det_sign");
    expect_word(in, t[8], "L");
    r.L = parse_hex(in, t[9], "case L");
    expect_word(in, t[10], "U");
    r.U = parse_hex(in, t[11], "case U");
    expect_word(in, t[12], "boxes");
    read_boxes(in, text.size(), t[13], "case", i, total_boxes, r.cells);
    c.cases.push_back(std::move(r));
  }
  std::string_view l = in.next("end");
  if (l.substr(0, 10) == "constants ") {
    // Appendix constants (docs/certificate.md): at least one record when the section exists.
    const auto t = split(in, l);
    expect_count(in, t, 2, "constants");
    const std::uint64_t n = parse_uint(in, t[1], 64, "constants");
    if (n == 0) in.fail("constants: 0 records (leave the section out instead)");
    {
      // question step1 S eta_bar LO HI u_r_max X u_r3_max X eta_bar_dot_max X K_g 9× W_g 6×
      // eps_g X: 31 tokens.
      Question& q = c.question;
      const auto u = split(in, in.next("question"));
      q.line = in.line();
      expect_count(in, u, 31, "question");
      expect_word(in, u[0], "question");
      expect_word(in, u[1], "step1");
      if (u[2] == "24")
        q.step1 = 24;
      else if (u[2] == "22")
        q.step1 = 22;
      else
        in.fail("question: step1 must be 22 or 24");
      expect_word(in, u[3], "eta_bar");
      q.eta_lo = parse_hex(in, u[4], "question eta_bar");
      q.eta_hi = parse_hex(in, u[5], "question eta_bar");
      expect_word(in, u[6], "u_r_max");
      q.u_r_max = parse_hex(in, u[7], "question u_r_max");
      expect_word(in, u[8], "u_r3_max");
      q.u_r3_max = parse_hex(in, u[9], "question u_r3_max");
      expect_word(in, u[10], "eta_bar_dot_max");
      q.eta_bar_dot_max = parse_hex(in, u[11], "question eta_bar_dot_max");
      expect_word(in, u[12], "K_g");
      for (std::size_t j = 0; j < 9; ++j) q.K[j] = parse_hex(in, u[13 + j], "question K_g");
      expect_word(in, u[22], "W_g");
      for (std::size_t j = 0; j < 6; ++j) q.W[j] = parse_hex(in, u[23 + j], "question W_g");
      expect_word(in, u[29], "eps_g");
      q.eps_g = parse_hex(in, u[30], "question eps_g");
    }
    for (std::uint64_t i = 0; i < n; ++i) {
      ConstantRecord k;
      const auto u = split(in, in.next("constant"));
      k.line = in.line();
      if (u.size() < 3) in.fail("constant: expected 'constant <j> <kind> ...'");
      expect_word(in, u[0], "constant");
      if (parse_uint(in, u[1], 64, "constant number") != i)
        in.fail("constant number out of sequence");
      std::size_t kind = 0;
      while (kind < kConstantKinds && u[2] != constant_kind_name(static_cast<ConstantKind>(kind)))
        ++kind;
      if (kind == kConstantKinds)
        in.fail(
            "constant: unknown kind (expected kappa24, inv_hg, f_g, x4_star, dfg_deta, f12, "
            "sigma1, q0, beta1, beta0, kappa22 or rho22)");
      k.kind = static_cast<ConstantKind>(kind);
      // The index of `upper`: kappa24 carries W_g (7 tokens) before it.
      const std::size_t at = k.kind == ConstantKind::kKappa24 ? 15 : 8;
      expect_count(in, u, at + 4, "constant");
      expect_word(in, u[3], "case");
      k.case_index = static_cast<std::size_t>(parse_uint(in, u[4], 64, "constant case"));
      expect_word(in, u[5], "eta_bar");
      k.eta_lo = parse_hex(in, u[6], "constant eta_bar");
      k.eta_hi = parse_hex(in, u[7], "constant eta_bar");
      if (k.kind == ConstantKind::kKappa24) {
        expect_word(in, u[8], "W_g");
        for (std::size_t j = 0; j < 6; ++j) k.W[j] = parse_hex(in, u[9 + j], "constant W_g");
      }
      expect_word(in, u[at], "upper");
      k.upper = parse_hex(in, u[at + 1], "constant upper");
      expect_word(in, u[at + 2], "boxes");
      read_boxes(in, text.size(), u[at + 3], "constant", i, total_boxes, k.cells);
      c.constants.push_back(std::move(k));
    }
    l = in.next("end");
  }
  if (l != "end") in.fail("expected 'end' (more boxes than declared, or more cases?)");
  if (!in.at_end()) in.fail("content after 'end'");
  return c;
}

}  // namespace skateproof::checker
