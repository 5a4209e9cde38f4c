#pragma once
/// A recorded evaluation (a tape) of a formula written once on a scalar T, and its replay in
/// Taylor arithmetic: the fifth scalar, for validated integration (validated/lohner.hpp).
///
/// Series<C> (taylor.hpp) re-evaluates the whole formula for each new Taylor order, and every
/// operation allocates its coefficient vector: the K coefficients of an ODE's solution cost
/// O(K³) operations per formula node. Here the formula is evaluated once on TapeVar, which
/// records each operation (a node: op and operand nodes) into a Tape, and the tape is then
/// replayed order by order, each node computing only its next coefficient from the known ones
/// (the scheme of automatic Taylor differentiation: Moore 1966; Griewank & Walther,
/// Evaluating Derivatives, ch. 13; kv's psa.hpp computes the same recurrences): O(K²) per
/// node, no allocation per operation. The recurrences are those of taylor.hpp, term by term,
/// and the replay's coefficients are checked against Series<C>'s (tests/scalar/tape_test.cpp).
///
/// The formulas never branch on a scalar's value (they compile for Interval and Series, which
/// have no comparisons), so one recording holds for every value of the inputs: the tape of a
/// vector field f(t, x) is recorded once and replayed at any (t0, x0) on any coefficient type C
/// (Interval, or AD<N, Interval> for the Jacobian of the Taylor map).
///
/// Constants are folded when recording (their Interval enclosures: sound), an operation on the
/// same operands is recorded once (common sub-expressions), a + 0, a · 1, a · (−1) and a · 0
/// are recorded as a, a, −a and 0 (exact for every real a, in every coefficient type), sin and
/// cos of one operand share one node pair, and nodes no output depends on are dropped.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/scalar/taylor.hpp"

namespace skateproof {

namespace tape_detail {

enum class Op : std::uint8_t {
  kConst,  // value in Tape::constant
  kTime,   // t = t0 + τ
  kVar,    // the state x_a
  kAdd,
  kSub,
  kNeg,
  kMul,
  kSqr,
  kDiv,
  kAddC,  // a + c (b: the constant node)
  kCSub,  // c − a
  kMulC,  // a · c
  kDivC,  // a / c
  kSqrt,
  kSin,    // the pair (sin a, cos a) at (this, this + 1)
  kCos,    // computed with the kSin before it
  kSinh,   // the pair (sinh a, cosh a) at (this, this + 1)
  kCosh,   // computed with the kSinh before it
  kTanh,   // y = tanh a, with d = 1 − y² at this + 1
  kTanhD,  // computed with the kTanh before it
  kAtan,   // y = atan a, y' = a' g with g = 1/(1 + a²) the node b
};

struct Node {
  Op op;
  int a = -1, b = -1;
};

}  // namespace tape_detail

class TapeVar;

/// The recording: nodes in evaluation order (operands before their uses).
class Tape {
 public:
  using Op = tape_detail::Op;
  using Node = tape_detail::Node;

  std::vector<Node> nodes;
  std::vector<Interval> constant;  // per node (kConst only; [0, 0] otherwise)
  std::vector<int> outputs;        // the node of each output
  int n_vars = 0;

  bool is_const(int i) const { return nodes[std::size_t(i)].op == Op::kConst; }
  int add(Op op, int a = -1, int b = -1) {
    nodes.push_back(Node{op, a, b});
    constant.emplace_back(0.0);
    return int(nodes.size()) - 1;
  }
  int add_const(const Interval& c) {
    const std::pair<std::uint64_t, std::uint64_t> key{bits(c.lower()), bits(c.upper())};
    const auto it = constants_.find(key);
    if (it != constants_.end()) return it->second;
    const int i = add(Op::kConst);
    constant.back() = c;
    constants_.emplace(key, i);
    return i;
  }
  /// The node (op, a, b), recorded once: asked again, it returns the first one (common
  /// subexpressions). The replay is the same recurrence on the same operands, so merging them
  /// changes no coefficient, bit for bit.
  int op(Op o, int a, int b = -1) {
    if (a + 1 >= (1 << 29) || b + 1 >= (1 << 29))  // the key holds 29 bits per operand
      throw std::length_error("tape: more than 2^29 nodes");
    const std::uint64_t key =
        (std::uint64_t(o) << 58) | (std::uint64_t(a + 1) << 29) | std::uint64_t(b + 1);
    const auto it = ops_.find(key);
    if (it != ops_.end()) return it->second;
    const int i = add(o, a, b);
    ops_.emplace(key, i);
    return i;
  }
  /// The (sin, cos), (sinh, cosh) or (tanh, 1 − tanh²) pair of node a, recorded once.
  int pair(Op op, int a) {
    auto& m = op == Op::kSin ? sincos_ : op == Op::kSinh ? sinhcosh_ : tanh_;
    const auto it = m.find(a);
    if (it != m.end()) return it->second;
    const int i = add(op, a);
    add(op == Op::kSin ? Op::kCos : op == Op::kSinh ? Op::kCosh : Op::kTanhD, a);
    m.emplace(a, i);
    return i;
  }

  /// Keeps only the nodes some output depends on (in order), renumbered.
  void prune() {
    const std::size_t n = nodes.size();
    std::vector<char> live(n, 0);
    for (int o : outputs) live[std::size_t(o)] = 1;
    for (std::size_t j = n; j-- > 0;) {
      const Node& d = nodes[j];
      if (d.op == Op::kVar) live[j] = 1;  // every state evolves, used or not
      if (!live[j]) continue;
      if (d.a >= 0 && d.op != Op::kVar) live[std::size_t(d.a)] = 1;
      if (d.b >= 0) live[std::size_t(d.b)] = 1;
      // A pair (and kTanh with its d) is computed by its first node into both.
      if (d.op == Op::kCos || d.op == Op::kCosh || d.op == Op::kTanhD) live[j - 1] = 1;
      if (d.op == Op::kSin || d.op == Op::kSinh || d.op == Op::kTanh) live[j + 1] = 1;
    }
    std::vector<int> map(n, -1);
    std::vector<Node> kept;
    std::vector<Interval> kept_c;
    for (std::size_t j = 0; j < n; ++j) {
      if (!live[j]) continue;
      Node d = nodes[j];
      if (d.a >= 0 && d.op != Op::kVar) d.a = map[std::size_t(d.a)];
      if (d.b >= 0) d.b = map[std::size_t(d.b)];
      map[j] = int(kept.size());
      kept.push_back(d);
      kept_c.push_back(constant[j]);
    }
    for (int& o : outputs) o = map[std::size_t(o)];
    nodes = std::move(kept);
    constant = std::move(kept_c);
    sincos_.clear();
    sinhcosh_.clear();
    tanh_.clear();
    ops_.clear();
    constants_.clear();
  }

 private:
  static std::uint64_t bits(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
  }
  struct PairHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& p) const {
      return std::hash<std::uint64_t>{}(p.first * 0x9E3779B97F4A7C15ULL ^ p.second);
    }
  };
  std::unordered_map<int, int> sincos_, sinhcosh_, tanh_;
  std::unordered_map<std::uint64_t, int> ops_;
  std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, int, PairHash> constants_;
};

namespace tape_detail {
inline thread_local Tape* current = nullptr;
inline Tape& tape() {
  if (!current) throw std::logic_error("TapeVar used outside a TapeRecording");
  return *current;
}
}  // namespace tape_detail

/// A scalar that records: its value is a node of the tape being recorded on this thread.
class TapeVar {
 public:
  using Op = tape_detail::Op;
  TapeVar() : TapeVar(0.0) {}
  TapeVar(double c) : id_(tape_detail::tape().add_const(Interval(c))) {}  // NOLINT: as T(0.5)
  TapeVar(const Interval& c) : id_(tape_detail::tape().add_const(c)) {}   // NOLINT
  static TapeVar node(int id) {
    TapeVar v(Private{});
    v.id_ = id;
    return v;
  }
  int id() const { return id_; }
  bool is_const() const { return tape_detail::tape().is_const(id_); }
  const Interval& value() const { return tape_detail::tape().constant[std::size_t(id_)]; }
  /// A constant that is exactly the point c: a + 0, a · 1 and a · (−1) are then recorded as a
  /// and −a (exact in every coefficient type), and a · 0 as 0 (exact for every real a: the
  /// derivative parts of constants in AD<1, TapeVar>).
  bool is_exactly(double c) const {
    return is_const() && value().lower() == c && value().upper() == c;
  }

  TapeVar& operator+=(const TapeVar& b) { return *this = *this + b; }
  TapeVar& operator-=(const TapeVar& b) { return *this = *this - b; }
  TapeVar& operator*=(const TapeVar& b) { return *this = *this * b; }
  TapeVar& operator/=(const TapeVar& b) { return *this = *this / b; }

  friend TapeVar operator+(const TapeVar& a, const TapeVar& b) {
    Tape& t = tape_detail::tape();
    if (a.is_const() && b.is_const()) return TapeVar(a.value() + b.value());
    if (b.is_exactly(0)) return a;
    if (a.is_exactly(0)) return b;
    if (b.is_const()) return node(t.op(Op::kAddC, a.id_, b.id_));
    if (a.is_const()) return node(t.op(Op::kAddC, b.id_, a.id_));
    return node(t.op(Op::kAdd, a.id_, b.id_));
  }
  friend TapeVar operator-(const TapeVar& a, const TapeVar& b) {
    Tape& t = tape_detail::tape();
    if (a.is_const() && b.is_const()) return TapeVar(a.value() - b.value());
    if (b.is_exactly(0)) return a;
    if (a.is_exactly(0)) return -b;
    if (b.is_const()) return node(t.op(Op::kAddC, a.id_, t.add_const(-b.value())));
    if (a.is_const()) return node(t.op(Op::kCSub, b.id_, a.id_));
    return node(t.op(Op::kSub, a.id_, b.id_));
  }
  TapeVar operator-() const {
    if (is_const()) return TapeVar(-value());
    return node(tape_detail::tape().op(Op::kNeg, id_));
  }
  friend TapeVar operator*(const TapeVar& a, const TapeVar& b) {
    Tape& t = tape_detail::tape();
    if (a.is_const() && b.is_const()) return TapeVar(a.value() * b.value());
    if (a.is_exactly(0) || b.is_exactly(0)) return TapeVar(0.0);
    if (b.is_exactly(1)) return a;
    if (a.is_exactly(1)) return b;
    if (b.is_exactly(-1)) return -a;
    if (a.is_exactly(-1)) return -b;
    if (b.is_const()) return node(t.op(Op::kMulC, a.id_, b.id_));
    if (a.is_const()) return node(t.op(Op::kMulC, b.id_, a.id_));
    if (a.id_ == b.id_) return node(t.op(Op::kSqr, a.id_));
    return node(t.op(Op::kMul, a.id_, b.id_));
  }
  friend TapeVar operator/(const TapeVar& a, const TapeVar& b) {
    Tape& t = tape_detail::tape();
    if (a.is_const() && b.is_const()) return TapeVar(a.value() / b.value());
    if (b.is_exactly(1)) return a;
    if (b.is_const()) return node(t.op(Op::kDivC, a.id_, b.id_));
    return node(t.op(Op::kDiv, a.id_, b.id_));
  }
  // Mixed with double constants, as the formulas write them.
  friend TapeVar operator+(const TapeVar& a, double c) { return a + TapeVar(c); }
  friend TapeVar operator+(double c, const TapeVar& a) { return TapeVar(c) + a; }
  friend TapeVar operator-(const TapeVar& a, double c) { return a - TapeVar(c); }
  friend TapeVar operator-(double c, const TapeVar& a) { return TapeVar(c) - a; }
  friend TapeVar operator*(const TapeVar& a, double c) { return a * TapeVar(c); }
  friend TapeVar operator*(double c, const TapeVar& a) { return TapeVar(c) * a; }
  friend TapeVar operator/(const TapeVar& a, double c) { return a / TapeVar(c); }
  friend TapeVar operator/(double c, const TapeVar& a) { return TapeVar(c) / a; }

 private:
  struct Private {};
  explicit TapeVar(Private) {}
  int id_ = -1;
};

inline TapeVar sqr(const TapeVar& a) { return a * a; }
inline TapeVar sqrt(const TapeVar& a) {
  if (a.is_const()) return TapeVar(sqrt(a.value()));
  return TapeVar::node(tape_detail::tape().op(tape_detail::Op::kSqrt, a.id()));
}
inline SinCos<TapeVar> sin_cos(const TapeVar& a) {
  if (a.is_const()) return {TapeVar(sin(a.value())), TapeVar(cos(a.value()))};
  const int i = tape_detail::tape().pair(tape_detail::Op::kSin, a.id());
  return {TapeVar::node(i), TapeVar::node(i + 1)};
}
inline TapeVar sin(const TapeVar& a) { return sin_cos(a).s; }
inline TapeVar cos(const TapeVar& a) { return sin_cos(a).c; }
inline TapeVar cosh(const TapeVar& a) {
  if (a.is_const()) return TapeVar(cosh(a.value()));
  return TapeVar::node(tape_detail::tape().pair(tape_detail::Op::kSinh, a.id()) + 1);
}
inline TapeVar sinh(const TapeVar& a) {
  if (a.is_const()) return TapeVar(sinh(a.value()));
  return TapeVar::node(tape_detail::tape().pair(tape_detail::Op::kSinh, a.id()));
}
inline TapeVar tanh(const TapeVar& a) {
  if (a.is_const()) return TapeVar(tanh(a.value()));
  Tape& t = tape_detail::tape();
  return TapeVar::node(t.pair(tape_detail::Op::kTanh, a.id()));
}
inline TapeVar atan(const TapeVar& a) {
  if (a.is_const()) return TapeVar(atan(a.value()));
  const TapeVar g = 1.0 / (1.0 + sqr(a));
  return TapeVar::node(tape_detail::tape().op(tape_detail::Op::kAtan, a.id(), g.id()));
}

/// Records f(t, x, dx) (N inputs and outputs) on this thread: the tape of a vector field.
template <int N, typename F>
Tape record_field(const F& f) {
  Tape tape;
  Tape* const saved = tape_detail::current;
  tape_detail::current = &tape;
  struct Restore {
    Tape* s;
    ~Restore() { tape_detail::current = s; }
  } restore{saved};
  const TapeVar t = TapeVar::node(tape.add(tape_detail::Op::kTime));
  std::array<TapeVar, N> x, dx;
  for (int i = 0; i < N; ++i) x[std::size_t(i)] = TapeVar::node(tape.add(tape_detail::Op::kVar, i));
  f(t, x, dx);
  for (int i = 0; i < N; ++i) tape.outputs.push_back(dx[std::size_t(i)].id());
  tape.n_vars = N;
  tape.prune();
  return tape;
}

/// The Taylor coefficients c_0..c_K of the solution of x' = f(t, x), x(t0) = x0, from the tape
/// of f, on the coefficient type C (x_{k+1} = f_k / (k + 1): coefficient k of f(t, x(t)) needs
/// x's coefficients 0..k only). `hook` ≥ 1 multiplies the coefficient of that order by
/// 1 + 2⁻¹⁰ (the must-fail test's wrong coefficient; 0: none).
template <typename C>
class TaylorReplay {
 public:
  explicit TaylorReplay(const Tape& tape) : tape_(tape) {}

  /// coefficients()[i][k] after run(): state i, order k ≤ K.
  template <std::size_t N>
  void run(const C& t0, const std::array<C, N>& x0, int K, int hook = 0) {
    using tape_detail::Op;
    const UpwardRoundingScope upward;  // only Interval operations below: no mode switches
    const std::size_t n = tape_.nodes.size(), S = std::size_t(K) + 1;
    K_ = K;
    co_.assign(n * S, lit<C>(0.0));
    std::vector<int> var_node(N, -1);
    for (std::size_t j = 0; j < n; ++j) {
      const auto& d = tape_.nodes[j];
      if (d.op == Op::kConst) co_[j * S] = lit<C>(tape_.constant[j]);
      if (d.op == Op::kTime) {
        co_[j * S] = t0;
        if (K >= 1) co_[j * S + 1] = lit<C>(1.0);
      }
      if (d.op == Op::kVar) {
        co_[j * S] = x0[std::size_t(d.a)];
        var_node[std::size_t(d.a)] = int(j);
      }
    }
    for (int k = 0; k <= K; ++k) {
      for (std::size_t j = 0; j < n; ++j) step(j, k);
      if (k == K) break;
      for (std::size_t i = 0; i < N; ++i) {
        if (var_node[i] < 0) continue;  // an input no output depends on
        C next = co_[std::size_t(tape_.outputs[i]) * S + std::size_t(k)] / lit<C>(double(k + 1));
        if (k + 1 == hook) next = next * lit<C>(1.0 + 0x1p-10);
        co_[std::size_t(var_node[i]) * S + std::size_t(k) + 1] = next;
      }
    }
    // The solution's coefficients: the inputs' (an input no output uses: constant).
    sol_.assign(N, std::vector<C>(S, lit<C>(0.0)));
    for (std::size_t i = 0; i < N; ++i) {
      if (var_node[i] < 0) {
        sol_[i][0] = x0[i];
        continue;
      }
      for (std::size_t k = 0; k < S; ++k) sol_[i][k] = co_[std::size_t(var_node[i]) * S + k];
    }
    // x_{K} of each state is f_{K−1}/K; the replay computed f up to order K, so x_{K+1}
    // is not needed: the caller asks for orders ≤ K.
  }
  const std::vector<std::vector<C>>& coefficients() const { return sol_; }
  /// f's coefficient k (≤ K) of output i after run().
  const C& output(int i, int k) const {
    return co_[std::size_t(tape_.outputs[std::size_t(i)]) * (std::size_t(K_) + 1) + std::size_t(k)];
  }

 private:
  const C& at(int node, int k) const {
    return co_[std::size_t(node) * (std::size_t(K_) + 1) + std::size_t(k)];
  }
  C& at(int node, int k) { return co_[std::size_t(node) * (std::size_t(K_) + 1) + std::size_t(k)]; }
  /// (1/k) Σ_{j=1}^{k} j a_j g_{k−j} (taylor.hpp's integral_term).
  C integral(int a, int g, int k) const {
    C s = at(a, 1) * at(g, k - 1);
    for (int j = 2; j <= k; ++j) s += lit<C>(double(j)) * at(a, j) * at(g, k - j);
    return s / lit<C>(double(k));
  }
  void step(std::size_t jj, int k) {
    using std::atan;
    using std::cos;
    using std::cosh;
    using std::sin;
    using std::sinh;
    using std::sqrt;
    using std::tanh;
    using tape_detail::Op;
    const auto& d = tape_.nodes[jj];
    const int j = int(jj), a = d.a, b = d.b;
    switch (d.op) {
      case Op::kConst:
      case Op::kTime:
      case Op::kVar:
      case Op::kCos:
      case Op::kCosh:
      case Op::kTanhD:
        return;
      case Op::kAdd:
        at(j, k) = at(a, k) + at(b, k);
        return;
      case Op::kSub:
        at(j, k) = at(a, k) - at(b, k);
        return;
      case Op::kNeg:
        at(j, k) = -at(a, k);
        return;
      case Op::kAddC:
        if (k == 0)
          at(j, 0) = at(a, 0) + at(b, 0);
        else
          at(j, k) = at(a, k);
        return;
      case Op::kCSub:
        if (k == 0)
          at(j, 0) = at(b, 0) - at(a, 0);
        else
          at(j, k) = -at(a, k);
        return;
      case Op::kMulC:
        at(j, k) = at(a, k) * at(b, 0);
        return;
      case Op::kDivC:
        at(j, k) = at(a, k) / at(b, 0);
        return;
      case Op::kMul: {
        C s = at(a, 0) * at(b, k);
        for (int i = 1; i <= k; ++i) s += at(a, i) * at(b, k - i);
        at(j, k) = s;
        return;
      }
      case Op::kSqr: {  // taylor.hpp's sqr: 2 Σ_{i<k−i} a_i a_{k−i} (+ sqr(a_{k/2}))
        C s = lit<C>(0.0);
        for (int i = 0; 2 * i < k; ++i) s += at(a, i) * at(a, k - i);
        s = lit<C>(2.0) * s;
        if (k % 2 == 0) s += sqr(at(a, k / 2));
        at(j, k) = s;
        return;
      }
      case Op::kDiv: {
        C s = at(a, k);
        for (int i = 0; i < k; ++i) s -= at(j, i) * at(b, k - i);
        at(j, k) = s / at(b, 0);
        return;
      }
      case Op::kSqrt: {
        if (k == 0) {
          at(j, 0) = sqrt(at(a, 0));
          return;
        }
        C s = at(a, k);
        for (int i = 1; i < k; ++i) s -= at(j, i) * at(j, k - i);
        at(j, k) = s / (lit<C>(2.0) * at(j, 0));
        return;
      }
      case Op::kSin:
        if (k == 0) {
          const SinCos<C> sc = sin_cos(at(a, 0));
          at(j, 0) = sc.s;
          at(j + 1, 0) = sc.c;
          return;
        }
        at(j, k) = integral(a, j + 1, k);
        at(j + 1, k) = -integral(a, j, k);
        return;
      case Op::kSinh:
        if (k == 0) {
          at(j, 0) = C(sinh(at(a, 0)));
          at(j + 1, 0) = C(cosh(at(a, 0)));
          return;
        }
        at(j, k) = integral(a, j + 1, k);
        at(j + 1, k) = integral(a, j, k);
        return;
      case Op::kTanh: {  // y_k from d_0..d_{k−1}, then d_k = δ_{k0} − Σ_{i ≤ k} y_i y_{k−i}
        if (k == 0)
          at(j, 0) = C(tanh(at(a, 0)));
        else
          at(j, k) = integral(a, j + 1, k);
        C s = at(j, 0) * at(j, k);
        for (int i = 1; i <= k; ++i) s += at(j, i) * at(j, k - i);
        at(j + 1, k) = lit<C>(k == 0 ? 1.0 : 0.0) - s;
        return;
      }
      case Op::kAtan:
        if (k == 0)
          at(j, 0) = C(atan(at(a, 0)));
        else
          at(j, k) = integral(a, b, k);
        return;
    }
  }

  const Tape& tape_;
  int K_ = 0;
  std::vector<C> co_;
  std::vector<std::vector<C>> sol_;
};

}  // namespace skateproof

namespace Eigen {

/// TapeVar as an Eigen scalar and as the value type of AutoDiffScalar, as Series<C>.
template <>
struct NumTraits<skateproof::TapeVar> : GenericNumTraits<skateproof::TapeVar> {
  using Real = skateproof::TapeVar;
  using NonInteger = skateproof::TapeVar;
  using Nested = skateproof::TapeVar;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1 };
  enum { ReadCost = 1, AddCost = 1, MulCost = 1 };
  static int digits10() { return std::numeric_limits<double>::digits10; }
  static int digits() { return std::numeric_limits<double>::digits; }
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<skateproof::TapeVar, double, BinaryOp> {
  using ReturnType = skateproof::TapeVar;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, skateproof::TapeVar, BinaryOp> {
  using ReturnType = skateproof::TapeVar;
};

}  // namespace Eigen

namespace skateproof {

/// An Interval with the partial derivatives by N ≤ 32 inputs that it depends on: forward-mode
/// autodiff that skips the zero partials (the mask says which are present; the others are
/// exactly 0). For the Jacobian of a tape's Taylor coefficients (TaylorReplay<SparseJet<N>>):
/// a closed-loop node depends on about 6 of the 16 states, so this costs about a third of
/// AD<N, Interval>. Its rules are AD's (tests/scalar/tape_test.cpp checks them against it).
template <int N>
struct SparseJet {
  static_assert(N <= 32, "SparseJet: at most 32 inputs");
  Interval v{0.0};
  std::uint32_t mask = 0;
  std::array<Interval, N> d{};

  SparseJet() = default;
  explicit SparseJet(const Interval& x) : v(x) {}
  static SparseJet variable(const Interval& x, int i) {
    SparseJet r(x);
    r.mask = 1u << i;
    r.d[std::size_t(i)] = Interval(1.0);
    return r;
  }
  const Interval& value() const { return v; }
  /// ∂/∂x_i (exactly 0 when i is not in the mask).
  Interval derivative(int i) const { return (mask >> i) & 1u ? d[std::size_t(i)] : Interval(0.0); }
  template <typename F>
  static void each(std::uint32_t m, F&& f) {
    while (m) {
      const int i = __builtin_ctz(m);
      m &= m - 1;
      f(std::size_t(i));
    }
  }
  /// r = a·x + b·y on the partials (x, y scalars; a term absent from a mask is 0).
  static SparseJet combine(const SparseJet& a, const Interval& x, const SparseJet& b,
                           const Interval& y, const Interval& value) {
    SparseJet r(value);
    r.mask = a.mask | b.mask;
    each(a.mask & b.mask, [&](std::size_t i) { r.d[i] = a.d[i] * x + b.d[i] * y; });
    each(a.mask & ~b.mask, [&](std::size_t i) { r.d[i] = a.d[i] * x; });
    each(b.mask & ~a.mask, [&](std::size_t i) { r.d[i] = b.d[i] * y; });
    return r;
  }
  /// The chain rule of a function of one argument: value fv, derivative fd.
  SparseJet chain(const Interval& fv, const Interval& fd) const {
    SparseJet r(fv);
    r.mask = mask;
    each(mask, [&](std::size_t i) { r.d[i] = d[i] * fd; });
    return r;
  }

  SparseJet& operator+=(const SparseJet& b) {
    v += b.v;
    each(mask & b.mask, [&](std::size_t i) { d[i] += b.d[i]; });
    each(b.mask & ~mask, [&](std::size_t i) { d[i] = b.d[i]; });
    mask |= b.mask;
    return *this;
  }
  SparseJet& operator-=(const SparseJet& b) {
    v -= b.v;
    each(mask & b.mask, [&](std::size_t i) { d[i] -= b.d[i]; });
    each(b.mask & ~mask, [&](std::size_t i) { d[i] = -b.d[i]; });
    mask |= b.mask;
    return *this;
  }
  friend SparseJet operator+(SparseJet a, const SparseJet& b) { return a += b; }
  friend SparseJet operator-(SparseJet a, const SparseJet& b) { return a -= b; }
  SparseJet operator-() const {
    SparseJet r = *this;
    r.v = -v;
    each(mask, [&](std::size_t i) { r.d[i] = -d[i]; });
    return r;
  }
  friend SparseJet operator*(const SparseJet& a, const SparseJet& b) {
    if (!b.mask) return a.chain(a.v * b.v, b.v);
    if (!a.mask) return b.chain(a.v * b.v, a.v);
    return combine(a, b.v, b, a.v, a.v * b.v);
  }
  /// q = a/b, q' = (a' − q b')/b.
  friend SparseJet operator/(const SparseJet& a, const SparseJet& b) {
    const Interval q = a.v / b.v;
    if (!b.mask) return a.chain(q, Interval(1.0) / b.v);
    SparseJet r(q);
    r.mask = a.mask | b.mask;
    each(a.mask & b.mask, [&](std::size_t i) { r.d[i] = (a.d[i] - q * b.d[i]) / b.v; });
    each(a.mask & ~b.mask, [&](std::size_t i) { r.d[i] = a.d[i] / b.v; });
    each(b.mask & ~a.mask, [&](std::size_t i) { r.d[i] = -(q * b.d[i]) / b.v; });
    return r;
  }
};

/// The pair with one sin and one cos of the value (the replay's kSin at order 0).
template <int N>
SinCos<SparseJet<N>> sin_cos(const SparseJet<N>& a) {
  const Interval s = sin(a.v), c = cos(a.v);
  return {a.chain(s, c), a.chain(c, -s)};
}
template <int N>
SparseJet<N> sin(const SparseJet<N>& a) {
  return a.chain(sin(a.v), cos(a.v));
}
template <int N>
SparseJet<N> cos(const SparseJet<N>& a) {
  return a.chain(cos(a.v), -sin(a.v));
}
template <int N>
SparseJet<N> sinh(const SparseJet<N>& a) {
  return a.chain(sinh(a.v), cosh(a.v));
}
template <int N>
SparseJet<N> cosh(const SparseJet<N>& a) {
  return a.chain(cosh(a.v), sinh(a.v));
}
template <int N>
SparseJet<N> tanh(const SparseJet<N>& a) {
  const Interval y = tanh(a.v);
  return a.chain(y, Interval(1.0) - sqr(y));
}
template <int N>
SparseJet<N> atan(const SparseJet<N>& a) {
  return a.chain(atan(a.v), Interval(1.0) / (Interval(1.0) + sqr(a.v)));
}
template <int N>
SparseJet<N> sqrt(const SparseJet<N>& a) {
  const Interval y = sqrt(a.v);
  return a.chain(y, Interval(1.0) / (Interval(2.0) * y));
}
template <int N>
SparseJet<N> sqr(const SparseJet<N>& a) {
  return a.chain(sqr(a.v), Interval(2.0) * a.v);
}

template <int N>
struct Literal<SparseJet<N>> {
  static SparseJet<N> make(double x) { return SparseJet<N>(Interval(x)); }
  static SparseJet<N> make(const Interval& x) { return SparseJet<N>(x); }
};

}  // namespace skateproof
